#pragma once
/// Records what a run's outputs need: ground-truth poses sampled at a fixed rate and every
/// detection; writes TUM trajectories and CSV.

#include "cmcl/sim/events.hpp"

#include <string>
#include <vector>

namespace cmcl::sim {

/// A pose at a sim time.
struct TimedPose {
  double t_s = 0.0;
  Pose2 pose;
};

/// A detection at a sim time.
struct TimedDetection {
  double t_s = 0.0;
  Detection detection;
};

/// Samples every robot's ground truth at `sample_rate_hz` (which must divide the step rate) and
/// keeps every detection.
class GroundTruthRecorder final : public EventSink {
 public:
  /// Throws std::invalid_argument unless `sample_rate_hz` divides `steps_per_second`.
  GroundTruthRecorder(std::size_t robots, int steps_per_second, int sample_rate_hz = 10);

  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override;
  void on_detection(std::int64_t step, const Detection& d) override;
  void on_step_end(std::int64_t step) override;

  const std::vector<TimedPose>& trajectory(int robot) const { return trajectories_[static_cast<std::size_t>(robot)]; }
  const std::vector<TimedDetection>& detections() const { return detections_; }
  /// The robot's true pose of the step so far (every step's, not only the samples').
  const Pose2& latest(int robot) const { return latest_[static_cast<std::size_t>(robot)]; }
  /// Whether the robot's ground truth has come (a recording may have none for a robot; then its
  /// trajectory holds the origin and means nothing).
  bool known(int robot) const { return known_[static_cast<std::size_t>(robot)]; }
  /// Steps between two samples.
  int sample_period_steps() const { return period_; }

 private:
  int steps_per_second_;
  int period_;
  std::vector<Pose2> latest_;
  std::vector<bool> known_;
  std::vector<std::vector<TimedPose>> trajectories_;
  std::vector<TimedDetection> detections_;
};

/// Writes `t x y z qx qy qz qw` per line (TUM, z = 0, rotation about z). Throws std::runtime_error.
void write_tum(const std::string& path, const std::vector<TimedPose>& trajectory);

/// Writes `time_s,observer,target,range_m,bearing_rad` with robot names. Throws std::runtime_error.
void write_detections_csv(const std::string& path, const std::vector<TimedDetection>& detections, const std::vector<std::string>& names);

}  // namespace cmcl::sim
