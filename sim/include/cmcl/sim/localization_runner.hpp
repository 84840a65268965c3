#pragma once
/// Runs every robot's particle filter on the event stream (live or replayed) and records the
/// estimates beside the ground truth, on the same timestamps.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/particle_filter.hpp"
#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/sim/channel.hpp"
#include "cmcl/sim/recorder.hpp"
#include "cmcl/world/map.hpp"

#include <map>
#include <memory>
#include <optional>

namespace cmcl::sim {

/// The filter's view of a map: the distance field of its occupied cells and its free cells.
/// Only what a real map gives, never the simulator's exact shapes.
localization::LocalizationMap make_localization_map(const world::OccupancyGrid& grid);

struct RunnerConfig {
  localization::FilterConfig filter;              ///< particles set per scenario (paper: 10000, Env3 2000)
  int sample_rate_hz = scenarios::kSampleRateHz;  ///< estimate and ground-truth sampling; divides the step rate
  localization::MethodId method;                  ///< single-robot MCL unless set
  localization::ExchangeConfig exchange;          ///< its detection noise is replaced by each observer camera's
  double gate_distance_m = 1.0;                   ///< a new message to a robot after this much observer motion ...
  double gate_angle_rad = 0.45;                   ///< ... or this much turning (paper Sec. III-B)
  bool keep_sender_beliefs = false;               ///< keep a copy of the sender's particles with every message
};

/// One message of a run, as exchanges.csv reports it.
struct ExchangeRecord {
  double sent_s = 0.0;
  std::optional<double> delivered_s;  ///< nothing when the channel lost it
  int sender = 0;
  int receiver = 0;
  std::size_t bytes = 0;
  double compress_ms = 0.0;  ///< wall time (not deterministic)
  double fuse_ms = 0.0;
  localization::ExchangeMessage message;  ///< what was sent, for pictures
  /// The sender's particles the message was compressed from (RunnerConfig::keep_sender_beliefs).
  std::optional<localization::ParticleSet> sender_belief;
};

/// One filter per robot, started as the scenario says (global, tracking, or delocalized at the
/// robot's first detection by another robot). Filter streams are "<robot>/filter" of `seed`.
class LocalizationRunner : public EventSink {
 public:
  LocalizationRunner(const scenarios::Scenario& scenario, const localization::LocalizationMap& map, const RunnerConfig& config,
                     std::uint64_t seed);

  void on_ground_truth(std::int64_t step, int robot, const localization::Pose2& p) override;
  void on_odometry(std::int64_t step, int robot, const localization::Pose2& p) override;
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override;
  void on_detection(std::int64_t step, const Detection& d) override;
  void on_step_end(std::int64_t step) override;

  std::size_t robot_count() const { return filters_.size(); }
  const localization::ParticleFilter& filter(int robot) const { return *filters_[static_cast<std::size_t>(robot)]; }
  localization::ParticleFilter& filter_mut(int robot) { return *filters_[static_cast<std::size_t>(robot)]; }
  const std::vector<TimedPose>& ground_truth(int robot) const { return truth_.trajectory(robot); }
  const std::vector<TimedPose>& estimates(int robot) const { return estimates_[static_cast<std::size_t>(robot)]; }
  const std::vector<TimedDetection>& detections() const { return truth_.detections(); }
  /// Sim time of the robot's delocalization (first detection of it), or a negative value.
  double delocalized_at_s(int robot) const { return delocalized_at_s_[static_cast<std::size_t>(robot)]; }
  /// t0 of the paper's metrics: arrival of the robot's first message (for single-robot MCL, when
  /// it would have arrived); nothing when the robot never got or would have got one.
  std::optional<double> first_message_s(int robot) const { return first_message_s_[static_cast<std::size_t>(robot)]; }
  const std::vector<ExchangeRecord>& exchanges() const { return exchanges_; }

 private:
  void exchange(std::int64_t step, const Detection& d);
  void deliver(double now_s);
  /// The exchange configuration with the detection noise of `observer`'s camera.
  const localization::ExchangeConfig& exchange_config(int observer) const { return exchange_configs_[static_cast<std::size_t>(observer)]; }

  const scenarios::Scenario& scenario_;
  RunnerConfig config_;
  std::vector<std::unique_ptr<localization::ParticleFilter>> filters_;
  GroundTruthRecorder truth_;
  std::vector<std::vector<TimedPose>> estimates_;
  std::vector<double> delocalized_at_s_;
  std::vector<std::optional<double>> first_message_s_;
  std::vector<localization::Pose2> odometry_;
  std::vector<localization::Rng> exchange_rngs_;
  std::vector<localization::ExchangeConfig> exchange_configs_;         ///< per observer
  std::map<std::pair<int, int>, localization::Pose2> last_sent_from_;  ///< (observer, target): observer odometry at the last send
  Channel channel_;
  std::vector<ExchangeRecord> exchanges_;
};

}  // namespace cmcl::sim
