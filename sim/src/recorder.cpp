#include "cmcl/sim/recorder.hpp"
#include "cmcl/core/csv.hpp"
#include "cmcl/core/output_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace cmcl::sim {

GroundTruthRecorder::GroundTruthRecorder(std::size_t robots, int steps_per_second, int sample_rate_hz)
    : steps_per_second_(steps_per_second),
      period_(steps_per_second / std::max(sample_rate_hz, 1)),
      latest_(robots),
      known_(robots, false),
      trajectories_(robots) {
  if (sample_rate_hz < 1 || period_ < 1 || steps_per_second % sample_rate_hz != 0) {
    throw std::invalid_argument("GroundTruthRecorder: a sample rate of " + std::to_string(sample_rate_hz) + " Hz does not divide " +
                                std::to_string(steps_per_second) + " steps per second");
  }
}

void GroundTruthRecorder::on_ground_truth(std::int64_t, int robot, const Pose2& p) {
  latest_[static_cast<std::size_t>(robot)] = p;
  known_[static_cast<std::size_t>(robot)] = true;
}

void GroundTruthRecorder::on_detection(std::int64_t step, const Detection& d) {
  detections_.push_back({step_time_s(step, steps_per_second_), d});
}

void GroundTruthRecorder::on_step_end(std::int64_t step) {
  if (step % period_ != 0) return;
  const double t = step_time_s(step, steps_per_second_);
  for (std::size_t i = 0; i < latest_.size(); ++i) trajectories_[i].push_back({t, latest_[i]});
}

void write_tum(const std::string& path, const std::vector<TimedPose>& trajectory) {
  std::string out;
  char line[160];
  for (const auto& s : trajectory) {
    const double half = 0.5 * s.pose.theta;
    std::snprintf(line, sizeof line, "%.3f %.6f %.6f 0 0 0 %.9f %.9f\n", s.t_s, s.pose.x, s.pose.y, std::sin(half), std::cos(half));
    out += line;
  }
  write_file(path, out);
}

void write_detections_csv(const std::string& path, const std::vector<TimedDetection>& detections, const std::vector<std::string>& names) {
  std::string out = csv::line({"time_s", "observer", "target", "range_m", "bearing_rad"});
  for (const auto& d : detections) {
    out += csv::line({csv::fixed(d.t_s, 3), names[static_cast<std::size_t>(d.detection.observer)],
                      names[static_cast<std::size_t>(d.detection.target)], csv::fixed(d.detection.measurement.range_m, 6),
                      csv::fixed(d.detection.measurement.bearing_rad, 6)});
  }
  write_file(path, out);
}

}  // namespace cmcl::sim
