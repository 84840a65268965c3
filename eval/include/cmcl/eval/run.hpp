#pragma once
/// One run of a scenario, the single path that `cmcl run`, `cmcl sim` and `cmcl eval` take: the
/// scenario's world, the simulator or a recorded event log as the source of sensor data, every
/// robot's particle filter with the exchange in the loop (unless only simulating), extra event
/// sinks (pictures, progress), and one summary per robot.

#include "cmcl/eval/metrics.hpp"
#include "cmcl/localization/exchange/registry.hpp"
#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/recorder.hpp"
#include "cmcl/sim/simulation.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <variant>
#include <string>
#include <vector>

namespace cmcl::eval {

/// What to run.
struct RunSpec {
  scenarios::Scenario scenario;
  /// The exchange methods, run side by side on the same events (one outcome each, equal to that
  /// of a run of the method alone). Default: single-robot MCL.
  std::vector<localization::MethodId> methods{localization::MethodId{}};
  bool localize = true;                   ///< false: simulation only (no filters, no exchange)
  std::optional<std::uint64_t> seed;      ///< default: the scenario's (or, replaying, the log's)
  std::optional<int> particles;           ///< per filter; default: the scenario's
  localization::ExchangeConfig exchange;  ///< the methods' parameters (default: the paper's)
  int threads = 1;                        ///< weighting threads per filter; results do not depend on it
  std::optional<std::string> replay_log;  ///< the sensor data from this event log instead of the simulator
  /// ... or from these events (a bag's: eval/bag_replay.hpp), recorded from this scenario.
  std::shared_ptr<const sim::EventSource> replay_events;
  /// The scenario's map when it is not loaded from its file (a bag carries it).
  std::shared_ptr<const world::Map> map;
  std::optional<std::string> record_log;          ///< write the simulated event stream here (live runs)
  int sample_rate_hz = scenarios::kSampleRateHz;  ///< ground truth and estimates, for the metrics; divides the step rate
  bool keep_sender_beliefs = false;               ///< each exchange keeps the sender's particles (beliefs/ of the run folder)
};

/// The shared channel over one run of one method (docs/metrics.md, "Network"): messages handed to
/// it and their fates, bytes sent on the link, mean and peak load (bits per second; the peak over
/// whole seconds, each message's bits spread over its time on a link of `bandwidth_bps`, or all in
/// the second it starts when the link is unlimited) and the queue delay (from being queued to the
/// first bit on the link) of the messages sent, median (the upper one of an even count) and maximum.
struct NetworkSummary {
  std::size_t messages = 0, delivered = 0, lost = 0, stale = 0;
  std::size_t bytes_sent = 0;
  double mean_load_bps = 0.0, peak_load_bps = 0.0;
  std::optional<double> queue_delay_s_median, queue_delay_s_max;
};
NetworkSummary summarize_network(const std::vector<sim::ExchangeRecord>& exchanges, double duration_s, double bandwidth_bps);

/// How one robot did: the fields of `metrics.json` and of a results row, with the same names.
struct RobotSummary {
  std::string robot;
  bool truth_known = true;        ///< false: a recording without this robot's ground truth (docs/ros.md)
  bool received_message = false;  ///< t0 is its first message's arrival (else when it would have arrived, or 0)
  RobotMetrics metrics;
  std::size_t exchanges = 0;    ///< messages received
  std::size_t bytes_total = 0;  ///< bytes received
  std::size_t exchanges_sent = 0;
  std::size_t bytes_sent = 0;
  std::optional<double> delocalized_at_s;
  /// Modes of the sender's belief behind the first message it received (docs/metrics.md).
  std::optional<double> first_sender_modes;
  std::string within_per_second;               ///< '1' / '0' within the thresholds at t0 + 0, 1, 2 ... s, to the run's end
  std::optional<double> elements_per_message;  ///< mean payload elements of the messages received
  /// Of the whole run, the same for every robot of it, so that team tables need no other file:
  /// robots in the scenario, and the shared network's bytes sent, messages lost or stale, mean
  /// load and longest queue delay (NetworkSummary).
  std::size_t team_robots = 0;
  std::size_t network_bytes = 0;
  std::size_t network_dropped = 0;
  double network_load_bps = 0.0;
  std::optional<double> queue_delay_max_s;
  /// Fidelity (docs/metrics.md, "Fidelity"), each the mean over the messages the robot received
  /// (sim::MessageFidelity); nothing without one. And the messages the gated fusion skipped.
  std::optional<double> sender_truth_mass, message_truth_mass, message_mmd, receiver_truth_mass_after, receiver_truth_mass_1s;
  std::size_t messages_skipped = 0;
  /// The filter's particle count after its updates, mean and most (docs/metrics.md, "Compute"): the
  /// scenario's count throughout without KLD-sampling.
  std::optional<double> particles_mean;
  std::size_t particles_peak = 0;
  std::string particles_per_second;  ///< the count at t0 + 0, 1, 2 ... s (as within_per_second), separated by spaces
  /// Wall time inside the loop, ms, median and total (not deterministic: `timing` fields): per
  /// message the robot received, its compression and encoding on the sender and its decoding and
  /// fusion here; per update of its filter (a correction and the predictions before it).
  std::optional<double> compress_ms_median, fuse_ms_median, update_ms_median;
  double compress_ms_total = 0.0, fuse_ms_total = 0.0, update_ms_total = 0.0;
};

/// One field of a summary, by the name `metrics.json` and the results rows both use.
struct SummaryField {
  using Value = std::variant<bool, std::size_t, double, std::optional<double>, std::string>;
  std::string_view name;
  Value (*get)(const RobotSummary&);
  /// Sets the field from its CSV text; throws std::invalid_argument or std::out_of_range.
  void (*set)(RobotSummary&, const std::string&);
  bool timing = false;  ///< a wall time, left out when results are compared
  bool truth = false;   ///< measured against the ground truth: null for a robot without it
};

/// Every field of RobotSummary but the robot's name, in the order of `metrics.json`.
std::span<const SummaryField> summary_fields();

/// Seconds after t0 covered by the within-per-second curve.
inline constexpr int kCurveSeconds = 120;

/// What a run produced with one method.
struct RunOutcome {
  localization::MethodId method;
  std::uint64_t seed = 0;
  int particles = 0;
  double sim_time_s = 0.0;                                ///< simulated seconds, live or replayed (to the last step of the log)
  double wall_s = 0.0;                                    ///< not deterministic
  std::vector<std::vector<sim::TimedPose>> ground_truth;  ///< per robot, at the sample rate
  std::vector<std::vector<sim::TimedPose>> estimates;     ///< per robot (empty without localization)
  std::vector<sim::TimedDetection> detections;
  std::vector<sim::ExchangeRecord> exchanges;
  NetworkSummary network;            ///< of `exchanges`
  std::vector<RobotSummary> robots;  ///< per robot (empty without localization)
};

/// A prepared run: built from its specification (map, filters, source of sensor data), so extra
/// sinks can look at it (`runner()`, `world()`) before `execute` streams the events.
class Run {
 public:
  /// Throws cmcl::InputError for a log that cannot be read or does not match the scenario.
  explicit Run(RunSpec spec);
  ~Run();
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  const RunSpec& spec() const { return spec_; }
  const scenarios::Scenario& scenario() const { return spec_.scenario; }
  const sim::SimWorld& world() const { return world_; }
  std::uint64_t seed() const { return seed_; }
  int particles() const { return particles_; }
  /// The filters and exchanges; null without localization.
  const sim::LocalizationRunner* runner() const { return runner_.get(); }

  /// Streams the run's events into the filters and `sinks`; `progress(sim_time_s, duration_s)`
  /// is called once per simulated second of a live run. One outcome per method of the spec (one
  /// without localization); `wall_s` is the whole run's. Call once.
  std::vector<RunOutcome> execute(const std::vector<sim::EventSink*>& sinks = {}, const std::function<void(double, double)>& progress = {});

 private:
  RunSpec spec_;
  sim::SimWorld world_;
  std::shared_ptr<const sim::EventSource> source_;  ///< replayed events, or null to simulate
  std::optional<std::uint64_t> log_seed_;
  std::uint64_t seed_ = 0;
  int particles_ = 0;
  std::optional<localization::LocalizationMap> map_;
  std::unique_ptr<sim::LocalizationRunner> runner_;
};

/// The summary of `robot` under the runner's `method`-th method after a run, whose network was `network`.
RobotSummary summarize_robot(const sim::LocalizationRunner& runner, const scenarios::Scenario& scenario, int robot, std::size_t method,
                             const NetworkSummary& network);

/// The header of an event log recorded from `scenario` with run seed `seed`.
sim::LogHeader log_header(const scenarios::Scenario& scenario, std::uint64_t seed);

/// Throws cmcl::InputError naming `log_path` unless the log was recorded from `scenario`: the same
/// robots, step rate and beam counts, and (unless not `fingerprint`) the same scenario fingerprint
/// (docs/event-log.md).
void check_log_matches(const std::string& log_path, const sim::LogHeader& log, const scenarios::Scenario& scenario,
                       bool fingerprint = true);

/// Whether a robot is scored in an evaluation: delocalized by the scenario or sent a message.
bool scored(const RobotSummary& summary, const scenarios::RobotSpec& spec);

}  // namespace cmcl::eval
