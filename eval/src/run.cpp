#include "cmcl/eval/run.hpp"

#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/world/map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <tuple>
#include <sstream>

namespace cmcl::eval {
namespace {

/// Ground truth and estimate of `robot` paired per sample time, for the metrics.
std::vector<Sample> run_samples(const sim::LocalizationRunner& runner, int robot, std::size_t method) {
  const auto& truth = runner.ground_truth(robot);
  const auto& estimate = runner.estimates(robot, method);
  std::vector<Sample> out;
  out.reserve(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) out.push_back({truth[k].t_s, truth[k].pose, estimate[k].pose});
  return out;
}

/// For t0 + 0, 1, 2 ... s, up to kCurveSeconds or the last item's time: the index of the last of
/// `items` (each with a time t_s, in order) at or before it; before the first, the first.
template <class T>
std::vector<std::size_t> at_each_second(const std::vector<T>& items, double t0_s) {
  std::vector<std::size_t> out;
  std::size_t k = 0;
  for (int tau = 0; tau <= kCurveSeconds && !items.empty(); ++tau) {
    const double t = t0_s + tau;
    if (t > items.back().t_s + 1e-9) break;
    while (k + 1 < items.size() && items[k + 1].t_s <= t + 1e-9) ++k;
    out.push_back(k);
  }
  return out;
}

/// '1' / '0': within the thresholds at t0 + 0, 1, 2 ... s (the sample at or before), to the end.
std::string within_per_second(const std::vector<Sample>& samples, double t0_s) {
  std::string out;
  for (const std::size_t k : at_each_second(samples, t0_s)) out += within(samples[k], {}) ? '1' : '0';
  return out;
}

/// The particle count after the last update at or before t0 + 0, 1, 2 ... s, to the last update,
/// separated by spaces.
std::string particles_per_second(const std::vector<sim::LocalizationRunner::ParticleCount>& counts, double t0_s) {
  std::string out;
  for (const std::size_t k : at_each_second(counts, t0_s)) out += (out.empty() ? "" : " ") + std::to_string(counts[k].particles);
  return out;
}

double parse_double(const std::string& text) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument("not a number: '" + text + "'");
  return v;
}
std::optional<double> parse_optional(const std::string& text) {
  return text.empty() ? std::nullopt : std::optional<double>(parse_double(text));
}
std::size_t parse_count(const std::string& text) {
  std::size_t used = 0;
  const auto v = std::stoull(text, &used);
  if (used != text.size() || text.find('-') != std::string::npos) throw std::invalid_argument("not a count: '" + text + "'");
  return v;
}
std::string parse_curve(const std::string& text) {
  if (text.find_first_not_of("01") != std::string::npos) throw std::invalid_argument("expected 0s and 1s, got '" + text + "'");
  return text;
}
std::string parse_counts(const std::string& text) {
  if (text.find_first_not_of("0123456789 ") != std::string::npos)
    throw std::invalid_argument("expected counts separated by spaces, got '" + text + "'");
  return text;
}
bool parse_bool(const std::string& text) {
  if (text != "0" && text != "1") throw std::invalid_argument("expected 0 or 1, got '" + text + "'");
  return text == "1";
}

// One row per field: its name, how to read it from a summary and how to set it from CSV text.
#define CMCL_FIELD_OF(name, member, parse, timing, truth)                                 \
  SummaryField {                                                                          \
    name, [](const RobotSummary& s) -> SummaryField::Value { return s.member; },          \
        [](RobotSummary& s, const std::string& t) { s.member = parse(t); }, timing, truth \
  }
#define CMCL_FIELD(name, member, parse) CMCL_FIELD_OF(name, member, parse, false, false)
#define CMCL_TRUTH(name, member, parse) CMCL_FIELD_OF(name, member, parse, false, true)
#define CMCL_TIMING(name, member, parse) CMCL_FIELD_OF(name, member, parse, true, false)
const SummaryField kSummaryFields[] = {
    CMCL_FIELD("received_message", received_message, parse_bool),
    CMCL_TRUTH("success", metrics.success, parse_bool),
    CMCL_FIELD("t0_s", metrics.t0_s, parse_double),
    CMCL_TRUTH("convergence_time_s", metrics.convergence_s, parse_optional),
    CMCL_TRUTH("ate_position_m", metrics.ate_position_m, parse_optional),
    CMCL_TRUTH("ate_heading_rad", metrics.ate_heading_rad, parse_optional),
    CMCL_TRUTH("final_position_error_m", metrics.final_position_error_m, parse_double),
    CMCL_TRUTH("final_heading_error_rad", metrics.final_heading_error_rad, parse_double),
    CMCL_TRUTH("mean_position_error_m", metrics.mean_position_error_m, parse_double),
    CMCL_TRUTH("mean_heading_error_rad", metrics.mean_heading_error_rad, parse_double),
    CMCL_FIELD("exchanges", exchanges, parse_count),
    CMCL_FIELD("bytes_total", bytes_total, parse_count),
    CMCL_FIELD("exchanges_sent", exchanges_sent, parse_count),
    CMCL_FIELD("bytes_sent", bytes_sent, parse_count),
    CMCL_FIELD("delocalized_at_s", delocalized_at_s, parse_optional),
    CMCL_FIELD("first_sender_modes", first_sender_modes, parse_optional),
    CMCL_TRUTH("within_per_second", within_per_second, parse_curve),
    CMCL_FIELD("elements_per_message", elements_per_message, parse_optional),
    CMCL_FIELD("team_robots", team_robots, parse_count),
    CMCL_FIELD("network_bytes", network_bytes, parse_count),
    CMCL_FIELD("network_dropped", network_dropped, parse_count),
    CMCL_FIELD("network_load_bps", network_load_bps, parse_double),
    CMCL_FIELD("queue_delay_max_s", queue_delay_max_s, parse_optional),
    CMCL_TRUTH("sender_truth_mass", sender_truth_mass, parse_optional),
    CMCL_TRUTH("message_truth_mass", message_truth_mass, parse_optional),
    CMCL_FIELD("message_mmd", message_mmd, parse_optional),
    CMCL_TRUTH("receiver_truth_mass_after", receiver_truth_mass_after, parse_optional),
    CMCL_TRUTH("receiver_truth_mass_1s", receiver_truth_mass_1s, parse_optional),
    CMCL_FIELD("messages_skipped", messages_skipped, parse_count),
    CMCL_FIELD("particles_mean", particles_mean, parse_optional),
    CMCL_FIELD("particles_peak", particles_peak, parse_count),
    CMCL_FIELD("particles_per_second", particles_per_second, parse_counts),
    CMCL_TIMING("compress_ms_median", compress_ms_median, parse_optional),
    CMCL_TIMING("compress_ms_total", compress_ms_total, parse_double),
    CMCL_TIMING("fuse_ms_median", fuse_ms_median, parse_optional),
    CMCL_TIMING("fuse_ms_total", fuse_ms_total, parse_double),
    CMCL_TIMING("update_ms_median", update_ms_median, parse_optional),
    CMCL_TIMING("update_ms_total", update_ms_total, parse_double),
};
#undef CMCL_TIMING
#undef CMCL_TRUTH
#undef CMCL_FIELD
#undef CMCL_FIELD_OF

/// The last step a stream of events ended: a replay's simulated duration.
class LastStep final : public sim::EventSink {
 public:
  void on_step_end(std::int64_t step) override { last = step; }
  std::int64_t last = 0;
};

/// The mean of the values added; nothing of none.
struct Mean {
  double total = 0.0;
  std::size_t count = 0;
  void add(std::optional<double> v) {
    if (v) total += *v, ++count;
  }
  std::optional<double> value() const { return count ? std::optional(total / static_cast<double>(count)) : std::nullopt; }
};

/// Median and total of wall times; no median of none.
std::pair<std::optional<double>, double> median_and_total(std::vector<double> ms) {
  double total = 0.0;
  for (const double v : ms) total += v;
  if (ms.empty()) return {std::nullopt, total};
  const auto middle = ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2);
  std::nth_element(ms.begin(), middle, ms.end());
  double median = *middle;
  if (ms.size() % 2 == 0) median = (median + *std::max_element(ms.begin(), middle)) / 2.0;
  return {median, total};
}

}  // namespace

std::span<const SummaryField> summary_fields() { return kSummaryFields; }

NetworkSummary summarize_network(const std::vector<sim::ExchangeRecord>& exchanges, double duration_s, double bandwidth_bps) {
  NetworkSummary n;
  n.messages = exchanges.size();
  std::vector<double> waits;
  // Bits on the link within the whole seconds a message starts or ends in, by the second's start:
  // the seconds other messages may share. The link carries one message at a time, so a second
  // wholly inside one message's time carries bandwidth_bps bits and no others.
  std::map<double, double> bits_per_second;
  for (const auto& e : exchanges) {
    n.delivered += e.fate == sim::Fate::kDelivered, n.lost += e.fate == sim::Fate::kLost, n.stale += e.fate == sim::Fate::kStale;
    if (e.fate == sim::Fate::kStale) continue;
    n.bytes_sent += e.bytes;
    waits.push_back(e.transmit_start_s - e.sent_s);
    const double end = e.transmit_start_s + (bandwidth_bps > 0.0 ? 8.0 * static_cast<double>(e.bytes) / bandwidth_bps : 0.0);
    const double first = std::floor(e.transmit_start_s), last = std::floor(end);
    bits_per_second[first] += sim::bits_on_link(e, bandwidth_bps, first, first + 1.0);
    if (last > first) bits_per_second[last] += sim::bits_on_link(e, bandwidth_bps, last, last + 1.0);
    if (last - first >= 2.0) n.peak_load_bps = std::max(n.peak_load_bps, bandwidth_bps);
  }
  for (const auto& [second, bits] : bits_per_second) n.peak_load_bps = std::max(n.peak_load_bps, bits);
  n.mean_load_bps = duration_s > 0 ? 8.0 * static_cast<double>(n.bytes_sent) / duration_s : 0.0;
  if (!waits.empty()) {
    std::sort(waits.begin(), waits.end());
    n.queue_delay_s_median = waits[waits.size() / 2];
    n.queue_delay_s_max = waits.back();
  }
  return n;
}

RobotSummary summarize_robot(const sim::LocalizationRunner& runner, const scenarios::Scenario& scenario, int robot, std::size_t method,
                             const NetworkSummary& network) {
  RobotSummary s;
  s.team_robots = scenario.robots.size();
  s.network_bytes = network.bytes_sent;
  s.network_dropped = network.lost + network.stale;
  s.network_load_bps = network.mean_load_bps;
  s.queue_delay_max_s = network.queue_delay_s_max;
  s.robot = scenario.robots[static_cast<std::size_t>(robot)].name;
  s.truth_known = runner.truth_known(robot);
  const std::vector<Sample> samples = run_samples(runner, robot, method);
  // t0: arrival of the robot's first message (paper Sec. VI-A); from the start for a robot that never gets one.
  const std::optional<double> first = runner.first_message_s(robot, method);
  s.received_message = first.has_value();
  s.metrics = compute_metrics(samples, first.value_or(0.0));
  std::vector<double> compress_ms, fuse_ms;
  std::size_t elements = 0;
  Mean sender_mass, message_mass, mmd, after, after_1s;
  for (const auto& e : runner.exchanges(method)) {
    if (e.receiver == robot && e.delivered_s) {
      if (s.exchanges == 0) s.first_sender_modes = e.sender_shape.modes;
      ++s.exchanges, s.bytes_total += e.bytes, elements += e.message.size();
      compress_ms.push_back(e.compress_ms), fuse_ms.push_back(e.fuse_ms);
      const sim::MessageFidelity& f = e.fidelity;
      sender_mass.add(f.sender_truth_mass), message_mass.add(f.message_truth_mass), mmd.add(f.message_mmd);
      after.add(f.receiver_after), after_1s.add(f.receiver_after_1s);
      s.messages_skipped += f.fused == false;
    }
    if (e.sender == robot) ++s.exchanges_sent, s.bytes_sent += e.bytes;
  }
  if (s.exchanges) s.elements_per_message = static_cast<double>(elements) / static_cast<double>(s.exchanges);
  s.sender_truth_mass = sender_mass.value(), s.message_truth_mass = message_mass.value(), s.message_mmd = mmd.value();
  s.receiver_truth_mass_after = after.value(), s.receiver_truth_mass_1s = after_1s.value();
  std::tie(s.compress_ms_median, s.compress_ms_total) = median_and_total(compress_ms);
  std::tie(s.fuse_ms_median, s.fuse_ms_total) = median_and_total(fuse_ms);
  std::tie(s.update_ms_median, s.update_ms_total) = median_and_total(runner.update_ms(robot, method));
  Mean particles;
  const auto& counts = runner.particle_counts(robot, method);
  for (const auto& c : counts) particles.add(static_cast<double>(c.particles)), s.particles_peak = std::max(s.particles_peak, c.particles);
  s.particles_mean = particles.value();
  s.particles_per_second = particles_per_second(counts, s.metrics.t0_s);
  if (runner.delocalized_at_s(robot) >= 0.0) s.delocalized_at_s = runner.delocalized_at_s(robot);
  s.within_per_second = s.truth_known ? within_per_second(samples, s.metrics.t0_s) : "";
  return s;
}

sim::LogHeader log_header(const scenarios::Scenario& scenario, std::uint64_t seed) {
  sim::LogHeader h;
  h.steps_per_second = static_cast<std::uint32_t>(scenario.steps_per_second);
  h.seed = seed;
  h.scenario_fingerprint = scenarios::scenario_fingerprint(scenario);
  for (const auto& r : scenario.robots) {
    h.robot_names.push_back(r.name);
    h.beams.push_back(static_cast<std::uint32_t>(r.lidar.beams));
  }
  return h;
}

void check_log_matches(const std::string& log_path, const sim::LogHeader& log, const scenarios::Scenario& scenario, bool fingerprint) {
  const sim::LogHeader expected = log_header(scenario, log.seed);
  const auto fail = [&](const std::string& problem) { throw cmcl::InputError(log_path, "event log", problem); };
  const auto list = [](const auto& items) {
    std::ostringstream out;
    for (std::size_t i = 0; i < items.size(); ++i) out << (i ? ", " : "") << items[i];
    return out.str();
  };
  if (log.robot_names != expected.robot_names) {
    fail("the log's robots are " + list(log.robot_names) + ", the scenario's " + list(expected.robot_names));
  }
  if (log.steps_per_second != expected.steps_per_second) {
    fail("the log has " + std::to_string(log.steps_per_second) + " steps per second, the scenario " +
         std::to_string(expected.steps_per_second));
  }
  if (log.beams != expected.beams) fail("the log's LiDAR beams are " + list(log.beams) + ", the scenario's " + list(expected.beams));
  if (fingerprint && log.scenario_fingerprint != expected.scenario_fingerprint) {
    fail("the log was recorded from another scenario, or another version of this one (the scenario fingerprints differ)");
  }
}

bool scored(const RobotSummary& summary, const scenarios::RobotSpec& spec) {
  return spec.filter_init == scenarios::FilterInit::kDelocalized || summary.received_message;
}

Run::Run(RunSpec spec)
    : spec_(std::move(spec)),
      world_(spec_.scenario, spec_.map ? spec_.map : std::make_shared<const world::Map>(world::load_map(spec_.scenario.map_path))) {
  const auto& scenario = spec_.scenario;
  if (spec_.replay_log) {
    std::shared_ptr<sim::EventLogReader> log;
    try {
      log = std::make_shared<sim::EventLogReader>(*spec_.replay_log);
    } catch (const sim::LogError& e) {
      throw cmcl::InputError(*spec_.replay_log, "event log", e.what());
    }
    check_log_matches(*spec_.replay_log, log->header(), scenario);
    log_seed_ = log->header().seed;
    source_ = std::move(log);
  } else if (spec_.replay_events) {
    source_ = spec_.replay_events;
  }
  seed_ = spec_.seed.value_or(log_seed_.value_or(scenario.seed));
  particles_ = spec_.particles.value_or(scenarios::particle_count(scenario));
  if (!source_) sim::check_event_log_size(scenario);
  if (!spec_.localize) return;
  sim::check_particles(scenario, particles_);
  map_.emplace(sim::make_localization_map(world_.map().grid));
  sim::RunnerConfig config;
  config.filter.particles = particles_;
  config.filter.threads = spec_.threads;
  config.filter.beam.z_rand = scenario.observation.z_rand;
  config.filter.beam.max_beams = scenario.compute.max_beams;
  config.filter.kld = scenario.compute.kld;
  config.methods = spec_.methods;
  config.exchange = spec_.exchange;
  config.sample_rate_hz = spec_.sample_rate_hz;
  config.keep_sender_beliefs = spec_.keep_sender_beliefs;
  runner_ = std::make_unique<sim::LocalizationRunner>(scenario, *map_, config, seed_);
}

Run::~Run() = default;

std::vector<RunOutcome> Run::execute(const std::vector<sim::EventSink*>& sinks, const std::function<void(double, double)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto& scenario = spec_.scenario;
  std::optional<sim::GroundTruthRecorder> recorder;
  std::vector<sim::EventSink*> all;
  if (runner_) {
    all.push_back(runner_.get());
  } else {
    recorder.emplace(scenario.robots.size(), scenario.steps_per_second, spec_.sample_rate_hz);
    all.push_back(&*recorder);
  }
  std::optional<sim::EventLogWriter> writer;
  if (spec_.record_log && !source_) {
    writer.emplace(*spec_.record_log, log_header(scenario, seed_));
    all.push_back(&*writer);
  }
  all.insert(all.end(), sinks.begin(), sinks.end());
  sim::FanOut fan_out(all);

  double sim_time_s = 0.0;
  if (source_) {
    LastStep last_step;
    sim::FanOut with_clock({&fan_out, &last_step});
    source_->replay(with_clock);
    sim_time_s = sim::step_time_s(last_step.last, scenario.steps_per_second);
  } else {
    sim::Simulation simulation(world_, seed_);
    simulation.start(fan_out);
    while (simulation.step(fan_out)) {
      if (progress && simulation.current_step() % scenario.steps_per_second == 0) progress(simulation.time_s(), scenario.duration_s);
    }
    sim_time_s = simulation.time_s();
    if (writer) writer->close();
  }

  RunOutcome common;
  common.seed = seed_;
  common.particles = particles_;
  common.sim_time_s = sim_time_s;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const int r = static_cast<int>(i);
    common.ground_truth.push_back(runner_ ? runner_->ground_truth(r) : recorder->trajectory(r));
  }
  common.detections = runner_ ? runner_->detections() : recorder->detections();
  common.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!runner_) return {common};
  std::vector<RunOutcome> outcomes;
  for (std::size_t m = 0; m < runner_->method_count(); ++m) {
    RunOutcome& out = outcomes.emplace_back(common);
    out.method = spec_.methods[m];
    out.exchanges = runner_->exchanges(m);
    out.network = summarize_network(out.exchanges, sim_time_s, scenario.channel.bandwidth_bps);
    for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
      out.estimates.push_back(runner_->estimates(static_cast<int>(i), m));
      out.robots.push_back(summarize_robot(*runner_, scenario, static_cast<int>(i), m, out.network));
    }
  }
  return outcomes;
}

}  // namespace cmcl::eval
