#pragma once
/// A run as a ROS 2 bag (docs/ros.md): an EventSink that writes every event, and what the filters
/// and the exchange make of it, as standard ROS 2 messages into DIR/run.mcap, with a rosbag2
/// metadata.yaml beside it. The scenario, the seed and the method travel in the file's metadata,
/// and a map file that is not bundled travels as an attachment, so `cmcl run --from-bag` needs
/// nothing but the bag.

#include "cmcl/eval/run.hpp"
#include "cmcl/ros/mcap.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace cmcl::eval {

/// Particles published per robot and PoseArray (evenly strided over the filter's set), and their rate.
inline constexpr std::size_t kBagParticles = 1000;
inline constexpr int kBagParticlesRateHz = 1;

/// The name of the file's metadata record that carries the run (docs/ros.md, "Run metadata").
inline constexpr const char* kBagRunMetadata = "cmcl_run";

class BagRecorder final : public sim::EventSink {
 public:
  /// Records `run` (its runner, when it localizes, is read at every step end) into `dir`/run.mcap.
  /// Throws cmcl::WriteError.
  BagRecorder(const std::filesystem::path& dir, const Run& run, const std::string& revision);
  ~BagRecorder() override;

  void on_ground_truth(std::int64_t step, int robot, const Pose2& map_T_robot) override;
  void on_odometry(std::int64_t step, int robot, const Pose2& odom_T_robot) override;
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override;
  void on_detection(std::int64_t step, const sim::Detection& detection) override;
  void on_step_end(std::int64_t step) override;
  /// Writes the file's summary and metadata.yaml; throws cmcl::WriteError.
  void close();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The nanoseconds of a step: step / steps_per_second s, rounded to the nearest ns.
std::int64_t step_time_ns(std::int64_t step, int steps_per_second);

}  // namespace cmcl::eval
