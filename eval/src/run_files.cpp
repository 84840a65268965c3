#include "cmcl/eval/run_files.hpp"
#include "cmcl/world/map.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/core/csv.hpp"
#include "cmcl/core/output_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

namespace cmcl::eval {

namespace {

/// A sender's particles as CSV `x,y,theta,w` (%.17g: they read back exactly), after a comment line
/// with the message's sender, receiver, time and detection.
std::string belief_csv(const sim::ExchangeRecord& e, const std::vector<scenarios::RobotSpec>& robots) {
  const auto& p = *e.sender_belief;
  char line[200];
  std::snprintf(line, sizeof line, "# sender %s receiver %s sent_s %.17g range_m %.9g bearing_rad %.9g\nx,y,theta,w\n",
                robots[static_cast<std::size_t>(e.sender)].name.c_str(), robots[static_cast<std::size_t>(e.receiver)].name.c_str(),
                e.sent_s, static_cast<double>(e.message.range_m), static_cast<double>(e.message.bearing_rad));
  std::string out = line;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", p.x[i], p.y[i], p.theta[i], p.weight[i]);
    out += line;
  }
  return out;
}

}  // namespace

std::vector<std::string> exchanges_columns() {
  return {"time_s",
          "sender",
          "receiver",
          "method",
          "bytes",
          "delivered_s",
          "compress_ms",
          "fuse_ms",
          "sender_n_eff",
          "sender_modes",
          "sender_spread_m",
          "transmit_start_s",
          "fate",
          "elements",
          "sender_truth_mass",
          "message_truth_mass",
          "message_mmd",
          "fused",
          "receiver_truth_mass_before",
          "receiver_truth_mass_after",
          "receiver_truth_mass_1s"};
}

std::string exchanges_csv(const std::vector<sim::ExchangeRecord>& exchanges, const std::vector<scenarios::RobotSpec>& robots,
                          localization::MethodId method) {
  const auto optional = [](const std::optional<double>& v) { return v ? csv::fixed(*v, 6) : std::string(); };
  std::string out = csv::line(exchanges_columns());
  for (const auto& e : exchanges) {
    const std::string delivered = e.delivered_s ? std::to_string(*e.delivered_s) : std::string(sim::fate_name(e.fate));
    const sim::MessageFidelity& f = e.fidelity;
    out += csv::line({csv::fixed(e.sent_s, 3),
                      robots[static_cast<std::size_t>(e.sender)].name,
                      robots[static_cast<std::size_t>(e.receiver)].name,
                      std::string(method.name()),
                      std::to_string(e.bytes),
                      delivered,
                      csv::fixed(e.compress_ms, 3),
                      csv::fixed(e.fuse_ms, 3),
                      csv::fixed(e.sender_shape.n_eff, 1),
                      std::to_string(e.sender_shape.modes),
                      csv::fixed(e.sender_shape.spread_m, 3),
                      csv::fixed(e.transmit_start_s, 3),
                      sim::fate_name(e.fate),
                      std::to_string(e.message.size()),
                      optional(f.sender_truth_mass),
                      optional(f.message_truth_mass),
                      csv::fixed(f.message_mmd, 6),
                      f.fused ? std::string(*f.fused ? "1" : "0") : std::string(),
                      optional(f.receiver_before),
                      optional(f.receiver_after),
                      optional(f.receiver_after_1s)});
  }
  return out;
}

nlohmann::ordered_json network_json(const NetworkSummary& n) {
  const auto optional = [](const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr); };
  return {{"messages", n.messages},
          {"delivered", n.delivered},
          {"lost", n.lost},
          {"stale", n.stale},
          {"bytes_sent", n.bytes_sent},
          {"mean_load_bps", n.mean_load_bps},
          {"peak_load_bps", n.peak_load_bps},
          {"queue_delay_s_median", optional(n.queue_delay_s_median)},
          {"queue_delay_s_max", optional(n.queue_delay_s_max)}};
}

nlohmann::ordered_json summary_json(const RobotSummary& summary, bool timing) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& field : summary_fields()) {
    if (field.timing != timing) continue;
    if (field.truth && !summary.truth_known) {
      j[std::string(field.name)] = nullptr;
      continue;
    }
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::optional<double>>) {
            j[std::string(field.name)] = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
          } else {
            j[std::string(field.name)] = v;
          }
        },
        field.get(summary));
  }
  return j;
}

nlohmann::ordered_json metrics_json(const Run& run, const RunOutcome& outcome, const std::string& revision) {
  nlohmann::ordered_json robots = nlohmann::ordered_json::object(), timing = nlohmann::ordered_json::object();
  for (const auto& r : outcome.robots) robots[r.robot] = summary_json(r, false), timing[r.robot] = summary_json(r, true);
  return {{"scenario", run.scenario().name},
          {"method", std::string(outcome.method.name())},
          {"seed", outcome.seed},
          {"particles", outcome.particles},
          {"revision", revision},
          {"wall_time_s", outcome.wall_s},
          {"robots", robots},
          {"network", network_json(outcome.network)},
          {"timing_ms", timing}};
}

nlohmann::ordered_json sim_json(const Run& run, const RunOutcome& outcome, const std::string& revision) {
  return {{"scenario", run.scenario().name},
          {"seed", outcome.seed},
          {"sim_time_s", outcome.sim_time_s},
          {"wall_time_s", outcome.wall_s},
          {"real_time_factor", outcome.wall_s > 0 ? outcome.sim_time_s / outcome.wall_s : 0.0},
          {"detections", outcome.detections.size()},
          {"revision", revision}};
}

void write_run_folder(const std::filesystem::path& dir, const Run& run, const RunOutcome& outcome, const std::string& revision) {
  const auto& robots = run.scenario().robots;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    names.push_back(robots[i].name);
    const bool truth = outcome.robots.empty() || outcome.robots[i].truth_known;
    if (truth) sim::write_tum((dir / (robots[i].name + "_gt.tum")).string(), outcome.ground_truth[i]);
    if (run.runner()) sim::write_tum((dir / (robots[i].name + "_est.tum")).string(), outcome.estimates[i]);
  }
  // The scenario as run, its map by absolute path, so `cmcl export bag DIR` can replay the folder's log.
  scenarios::Scenario as_run = run.scenario();
  if (world::resolve_map_path(as_run.environment) == as_run.environment) {
    as_run.environment = std::filesystem::absolute(as_run.map_path).lexically_normal().string();
  }
  write_file(dir / "scenario.yaml", scenarios::write_scenario(as_run), Durability::kAtomic);
  if (run.runner()) {
    write_file(dir / "exchanges.csv", exchanges_csv(outcome.exchanges, robots, outcome.method));
    for (std::size_t k = 0; k < outcome.exchanges.size(); ++k) {
      const auto& e = outcome.exchanges[k];
      if (!e.sender_belief) continue;
      std::filesystem::create_directories(dir / "beliefs");
      write_file(dir / "beliefs" / ("message_" + std::to_string(k) + ".csv"), belief_csv(e, robots));
    }
    write_file(dir / "metrics.json", metrics_json(run, outcome, revision).dump() + "\n");
  } else {
    sim::write_detections_csv((dir / "detections.csv").string(), outcome.detections, names);
    write_file(dir / "sim.json", sim_json(run, outcome, revision).dump() + "\n");
  }
}

}  // namespace cmcl::eval
