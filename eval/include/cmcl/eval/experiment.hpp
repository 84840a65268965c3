#pragma once
/// The paper's experiment (Sec. V-E): every scenario x method x repeat, the repeats using
/// different localization seeds on the same recorded sensor data.

#include "cmcl/eval/run.hpp"
#include "cmcl/localization/exchange_message.hpp"
#include "cmcl/sim/localization_runner.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cmcl::eval {

/// One evaluation to run.
struct EvaluationTask {
  std::string scenario_file;
  std::string scenario;           ///< its name
  std::string environment;        ///< env1, env2, env3 or the map file's stem
  localization::MethodId method;  ///< single-robot MCL unless set
  int repeat = 0;
  /// Unique name, also the file name of its result: scenario__method__rK.
  std::string key() const;
};

/// The result of one evaluated robot: every robot delocalized or sent a message (robot B in the
/// paper's scenarios).
struct EvaluationResult {
  EvaluationTask task;
  std::uint64_t seed = 0;  ///< localization seed of this repeat
  RobotSummary summary;
  double wall_s = 0.0;
  std::string revision;
};

/// Scenario files of a suite: "paper" (the bundled suite), a folder (those its index.yaml lists
/// when it has one, else its *.yaml files and those of its subfolders, each read the same way),
/// or an index.yaml file.
/// Sorted. Throws cmcl::InputError.
std::vector<std::string> suite_files(const std::string& suite, const std::string& paper_suite_dir);

/// Tasks for the files: every method and repeat; `quick` keeps one scenario per environment and
/// one repeat; a shard (index in [0, count)) keeps every count-th (scenario, repeat) pair with all
/// its methods, so that its evaluation units stay whole.
std::vector<EvaluationTask> make_tasks(const std::vector<std::string>& files, const std::vector<localization::MethodId>& methods,
                                       int repeats, bool quick, int shard_index, int shard_count);

/// The tasks grouped into evaluation units, one per (scenario, repeat), in order of first appearance.
std::vector<std::vector<EvaluationTask>> evaluation_units(const std::vector<EvaluationTask>& tasks);

/// Records the scenario's event log (simulating once) into `log_path` unless it exists.
void record_log(const std::string& scenario_file, const std::string& log_path);

/// Replays the scenario's log once for all tasks of `unit` (one scenario and repeat, any methods):
/// the methods share each filter until their first difference (docs/determinism.md). One list of
/// results per task; each equals what evaluating the task alone gives, but wall_s, which is the
/// unit's. Results are byte-identical whatever runs beside it and whatever the thread count.
std::vector<std::vector<EvaluationResult>> evaluate_unit(const std::vector<EvaluationTask>& unit, const std::string& log_path,
                                                         const std::string& revision, int threads = 1);
/// One task alone: evaluate_unit of a unit of one.
std::vector<EvaluationResult> evaluate(const EvaluationTask& task, const std::string& log_path, const std::string& revision,
                                       int threads = 1);

/// CSV of results: a header and one line per result (the per-second curve in the last column).
std::string results_csv_header();
std::string results_csv_row(const EvaluationResult& r);
/// Parses rows written by results_csv_row; throws cmcl::InputError "file:line: column: problem"
/// on a bad row.
std::vector<EvaluationResult> parse_results_csv(const std::string& text, const std::string& file);

/// The rows of one evaluation file, checked: this version's header, at least one row, every row
/// of the task `key` (when given), no robot twice. Throws cmcl::InputError naming the file.
std::vector<EvaluationResult> read_evaluation_file(const std::string& path, const std::string& key = "");

}  // namespace cmcl::eval
