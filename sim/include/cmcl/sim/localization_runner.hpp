#pragma once
/// Runs every robot's particle filter on the event stream (live or replayed) and records the
/// estimates beside the ground truth, on the same timestamps. Several exchange methods can run
/// side by side on one event stream: each robot's filter is shared by the methods until a method
/// delivers the robot its first message, and copied for that method then (docs/determinism.md).

#include "cmcl/localization/estimate.hpp"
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
  /// Run side by side on the same events, each with its own exchange and channel; the results of
  /// every method are those of a runner with that method alone. Default: single-robot MCL.
  std::vector<localization::MethodId> methods{localization::MethodId{}};
  localization::ExchangeConfig exchange;  ///< its detection noise is replaced by each observer camera's
  double gate_distance_m = 1.0;           ///< a new message to a robot after this much observer motion ...
  double gate_angle_rad = 0.45;           ///< ... or this much turning (paper Sec. III-B)
  bool keep_sender_beliefs = false;       ///< keep a copy of the sender's particles with every message
};

/// What the simulator's truth says of one message (docs/metrics.md, "Fidelity"), with the
/// position that the message is about: the receiver's, or for a reply the sender's own.
struct MessageFidelity {
  /// Share of the sender's hypotheses within kTruthRadiusM of it, and the message's density there;
  /// nothing when the robot it is about has no ground truth (a recording without it).
  std::optional<double> sender_truth_mass, message_truth_mass;
  double message_mmd = 0.0;  ///< between the message and the sender's hypotheses
  /// The receiver's particle mass near its true pose (localization::pose_mass_near) just before
  /// the fusion, just after it, and 1 s after it; nothing for a message never delivered, before
  /// the run's end, or to a robot without ground truth.
  std::optional<double> receiver_before, receiver_after, receiver_after_1s;
  std::optional<bool> fused;  ///< delivered: whether the fusion rule took it (the gated rule may skip it)
};

/// One message of a run, as exchanges.csv reports it.
struct ExchangeRecord {
  double sent_s = 0.0;
  std::optional<double> delivered_s;  ///< nothing when the channel lost it or it was stale
  double transmit_start_s = 0.0;      ///< its first bit on the shared link (after the queue)
  Fate fate = Fate::kDelivered;
  int sender = 0;
  int receiver = 0;
  std::size_t bytes = 0;
  double compress_ms = 0.0;  ///< wall time (not deterministic)
  double fuse_ms = 0.0;
  localization::ExchangeMessage message;   ///< what was sent, for pictures
  localization::BeliefShape sender_shape;  ///< of the sender's particles it was compressed from
  MessageFidelity fidelity;
  /// The sender's particles the message was compressed from (RunnerConfig::keep_sender_beliefs).
  std::optional<localization::ParticleSet> sender_belief;
};

/// Bits of message `e` on a link of `bandwidth_bps` (0: unlimited, every bit at the start) within
/// [from_s, to_s): its bits spread evenly over its time on the link; none for a stale message.
double bits_on_link(const ExchangeRecord& e, double bandwidth_bps, double from_s, double to_s);

/// One filter per robot, started as the scenario says (global, tracking, or delocalized at the
/// robot's first detection by another robot). Filter streams are "<robot>/filter" of `seed`.
/// Accessors take the index of a method in RunnerConfig::methods.
class LocalizationRunner : public EventSink {
 public:
  LocalizationRunner(const scenarios::Scenario& scenario, const localization::LocalizationMap& map, const RunnerConfig& config,
                     std::uint64_t seed);

  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override;
  void on_odometry(std::int64_t step, int robot, const Pose2& p) override;
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override;
  void on_detection(std::int64_t step, const Detection& d) override;
  void on_step_end(std::int64_t step) override;

  std::size_t robot_count() const { return scenario_.robots.size(); }
  std::size_t method_count() const { return branches_.size(); }
  const localization::ParticleFilter& filter(int robot, std::size_t method = 0) const { return *branches_[method].filters[index(robot)]; }
  const std::vector<TimedPose>& ground_truth(int robot) const { return truth_.trajectory(robot); }
  /// Whether the robot's ground truth came with the events (docs/ros.md: a recording may lack it).
  bool truth_known(int robot) const { return truth_.known(robot); }
  const std::vector<TimedPose>& estimates(int robot, std::size_t method = 0) const { return branches_[method].estimates[index(robot)]; }
  const std::vector<TimedDetection>& detections() const { return truth_.detections(); }
  /// Sim time of the robot's delocalization (first detection of it), or a negative value.
  double delocalized_at_s(int robot) const { return delocalized_at_s_[index(robot)]; }
  /// t0 of the paper's metrics: arrival of the robot's first message (for single-robot MCL, when
  /// it would have arrived); nothing when the robot never got or would have got one.
  std::optional<double> first_message_s(int robot, std::size_t method = 0) const { return branches_[method].first_message_s[index(robot)]; }
  const std::vector<ExchangeRecord>& exchanges(std::size_t method = 0) const { return branches_[method].exchanges; }
  /// Wall time of each update of the robot's filter, ms (not deterministic): a correction and the
  /// predictions since the one before; a filter shared by several methods counts for each of them.
  const std::vector<double>& update_ms(int robot, std::size_t method = 0) const { return branches_[method].update_ms[index(robot)]; }
  /// The robot's particle count after each update of its filter and the update's sim time
  /// (docs/models.md, "Adaptive particle counts": constant without KLD).
  struct ParticleCount {
    double t_s = 0.0;
    std::size_t particles = 0;
  };
  const std::vector<ParticleCount>& particle_counts(int robot, std::size_t method = 0) const {
    return branches_[method].particle_counts[index(robot)];
  }
  /// Filters updated per event: one per robot, plus one per method that has delivered it a message.
  std::size_t distinct_filters() const;

 private:
  using FilterPtr = std::shared_ptr<localization::ParticleFilter>;
  /// One method's side of the run: its exchange streams, channel, messages and results, and per
  /// robot the filter it sees (shared with other methods until the robot's first message).
  struct Branch {
    localization::MethodId method;
    std::vector<FilterPtr> filters;
    std::vector<Rng> exchange_rngs;
    Channel channel;
    std::vector<ExchangeRecord> exchanges;
    std::vector<std::optional<double>> first_message_s;
    std::vector<std::vector<TimedPose>> estimates;
    std::vector<std::vector<double>> update_ms;
    std::vector<std::vector<ParticleCount>> particle_counts;
    std::vector<double> predict_ms;           ///< of the predictions since the robot's last correction
    std::map<std::pair<int, int>, int> sent;  ///< (sender, receiver): messages sent, for max_messages
    /// Messages delivered less than 1 s ago: (index in `exchanges`, when the receiver's mass is due).
    std::vector<std::pair<std::size_t, double>> pending_after_1s;
  };

  static std::size_t index(int robot) { return static_cast<std::size_t>(robot); }
  void exchange(Branch& branch, double t, const Detection& d);
  /// Compresses the belief of the detection's observer for its target, or with `reply` the
  /// target's own for the observer, and hands it to the channel, unless the policy holds it back.
  void send(Branch& branch, double t, const Detection& d, bool reply);
  /// Whether the exchange policy lets `sender` send (its spread at most max_sender_spread_m);
  /// the shape it looked at into `shape`.
  bool willing(const localization::ParticleFilter& sender, std::optional<localization::BeliefShape>* shape = nullptr) const;
  void deliver(Branch& branch, double now_s);
  /// What the truth says of `message`, compressed from `hypotheses`, about the position `truth`
  /// (none: the truth's measures stay empty); the MMD's draws from the stream "fidelity" of the
  /// run seed, index `index`.
  MessageFidelity fidelity(const localization::ExchangeMessage& message, const std::vector<Eigen::Vector2d>& hypotheses,
                           const std::optional<Eigen::Vector2d>& truth, std::size_t index) const;
  /// The receiver's mass near its true pose for the messages delivered 1 s before `now_s`.
  void measure_after_1s(Branch& branch, double now_s);
  /// The filter of `robot` that `branch` alone will change: a copy when other methods share it.
  localization::ParticleFilter& own_filter(Branch& branch, int robot);
  /// Calls `f` once for every distinct filter of `robot`.
  template <class F>
  void for_each_filter(int robot, F&& f);
  /// As for_each_filter, timing each call for the methods that see the filter; `f` returns
  /// whether it corrected the filter, which ends an update (at sim time `t_s`).
  template <class F>
  void timed_for_each_filter(int robot, double t_s, F&& f);
  /// The exchange configuration with the detection noise of `observer`'s camera.
  const localization::ExchangeConfig& exchange_config(int observer) const { return exchange_configs_[index(observer)]; }

  const scenarios::Scenario& scenario_;
  RunnerConfig config_;
  std::uint64_t seed_;
  GroundTruthRecorder truth_;
  std::vector<double> delocalized_at_s_;
  std::vector<Pose2> odometry_;
  std::vector<std::optional<Pose2>> odometry_origin_;           ///< each robot's first odometry pose
  std::vector<localization::ExchangeConfig> exchange_configs_;  ///< per observer
  std::map<std::pair<int, int>, Pose2> last_sent_from_;         ///< (observer, target): observer odometry at the last send
  std::vector<Branch> branches_;
  std::vector<std::vector<localization::ParticleFilter*>> distinct_;  ///< per robot, the filters of all branches once each
};

}  // namespace cmcl::sim
