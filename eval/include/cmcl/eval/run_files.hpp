#pragma once
/// The files of a run folder (docs/cli.md): trajectories as TUM, exchanges.csv and metrics.json for
/// a run with localization, detections.csv and sim.json for a simulation only.

#include "cmcl/eval/run.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cmcl::eval {

/// A summary's fields as a JSON object (the names of `summary_fields`): the deterministic ones, or
/// with `timing` the wall times.
nlohmann::ordered_json summary_json(const RobotSummary& summary, bool timing = false);

/// The shared channel over a run (NetworkSummary) as a JSON object of the same names.
nlohmann::ordered_json network_json(const NetworkSummary& network);

/// metrics.json: scenario, method, seed, particles, revision, wall_time_s, robots by name, the
/// network (network_json), and timing_ms, the robots' wall times by name.
nlohmann::ordered_json metrics_json(const Run& run, const RunOutcome& outcome, const std::string& revision);

/// sim.json: scenario, seed, sim and wall time, real-time factor, detections, revision.
nlohmann::ordered_json sim_json(const Run& run, const RunOutcome& outcome, const std::string& revision);

/// The columns of exchanges.csv (docs/cli.md), one row per message.
std::vector<std::string> exchanges_columns();
/// exchanges.csv of one method's messages: the header, then a row per message.
std::string exchanges_csv(const std::vector<sim::ExchangeRecord>& exchanges, const std::vector<scenarios::RobotSpec>& robots,
                          localization::MethodId method);

/// Writes the run's files into `dir` (which exists), each atomically; throws cmcl::WriteError
/// naming a file that cannot be written.
void write_run_folder(const std::filesystem::path& dir, const Run& run, const RunOutcome& outcome, const std::string& revision);

}  // namespace cmcl::eval
