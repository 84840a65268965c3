#include "cmcl/sim/recorder.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace cmcl::sim {

GroundTruthRecorder::GroundTruthRecorder(std::size_t robots, int steps_per_second, int sample_rate_hz)
    : steps_per_second_(steps_per_second), period_(steps_per_second / sample_rate_hz), latest_(robots), trajectories_(robots) {}

void GroundTruthRecorder::on_ground_truth(std::int64_t, int robot, const localization::Pose2& p) {
  latest_[static_cast<std::size_t>(robot)] = p;
}

void GroundTruthRecorder::on_detection(std::int64_t step, const Detection& d) {
  detections_.push_back({step_time_s(step, steps_per_second_), d});
}

void GroundTruthRecorder::on_step_end(std::int64_t step) {
  if (step % period_ != 0) return;
  const double t = step_time_s(step, steps_per_second_);
  for (std::size_t i = 0; i < latest_.size(); ++i) trajectories_[i].push_back({t, latest_[i]});
}

namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write file");
  return out;
}

}  // namespace

void write_tum(const std::string& path, const std::vector<TimedPose>& trajectory) {
  std::ofstream out = open_for_writing(path);
  char line[160];
  for (const auto& s : trajectory) {
    const double half = 0.5 * s.pose.theta;
    std::snprintf(line, sizeof line, "%.3f %.6f %.6f 0 0 0 %.9f %.9f\n", s.t_s, s.pose.x, s.pose.y, std::sin(half), std::cos(half));
    out << line;
  }
  if (!out) throw std::runtime_error(path + ": writing failed");
}

void write_detections_csv(const std::string& path, const std::vector<TimedDetection>& detections, const std::vector<std::string>& names) {
  std::ofstream out = open_for_writing(path);
  out << "time_s,observer,target,range_m,bearing_rad\n";
  char line[200];
  for (const auto& d : detections) {
    std::snprintf(line, sizeof line, "%.3f,%s,%s,%.6f,%.6f\n", d.t_s, names[static_cast<std::size_t>(d.detection.observer)].c_str(),
                  names[static_cast<std::size_t>(d.detection.target)].c_str(), d.detection.measurement.range_m,
                  d.detection.measurement.bearing_rad);
    out << line;
  }
  if (!out) throw std::runtime_error(path + ": writing failed");
}

}  // namespace cmcl::sim
