#pragma once
/// The paper's experiment (Sec. V-E): every scenario x method x repeat, the repeats using
/// different localization seeds on the same recorded sensor data.

#include "cmcl/eval/run.hpp"
#include "cmcl/eval/sweep.hpp"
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
  SweepPoint point;               ///< its --set and --sweep settings
  std::uint64_t fingerprint = 0;  ///< of its scenario at the point: the event log it replays
  /// Of the whole scenario at the point (scenarios::definition_fingerprint): results carry it, so
  /// that results of two scenarios of one name never mix.
  std::uint64_t definition = 0;
  /// Unique name, also the file name of its result: scenario__method__rK, after the point's
  /// label and "__" when it has one.
  std::string key() const;
  /// The name of its result file without ".csv": the key, or where the key is longer than a file
  /// name may be (a point of many settings) its first 180 bytes, '~' and the key's 64-bit hash.
  std::string file_stem() const;
};

/// EvaluationTask::file_stem of a key.
std::string evaluation_file_stem(const std::string& key);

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

/// Tasks for the files at every point: every method and repeat; `quick` keeps one scenario per
/// environment and one repeat; a shard (index in [0, count)) keeps every count-th (point,
/// scenario, repeat) unit with all its methods, so that units stay whole. Every scenario is read
/// at every point, so a bad setting is a cmcl::InputError before anything runs.
std::vector<EvaluationTask> make_tasks(const std::vector<std::string>& files, const std::vector<localization::MethodId>& methods,
                                       int repeats, bool quick, int shard_index, int shard_count,
                                       const std::vector<SweepPoint>& points = {SweepPoint{}});

/// The tasks grouped into evaluation units, one per (point, scenario, repeat), in order of first
/// appearance.
std::vector<std::vector<EvaluationTask>> evaluation_units(const std::vector<EvaluationTask>& tasks);

/// Records the event log of the task's scenario at its point (simulating once) into `log_path`
/// unless it exists.
void record_log(const EvaluationTask& task, const std::string& log_path);
/// The scenario file's event log, without settings.
void record_log(const std::string& scenario_file, const std::string& log_path);

/// Replays the scenario's log once for all tasks of `unit` (one point, scenario and repeat, any methods):
/// the methods share each filter until their first difference (docs/determinism.md). One list of
/// results per task; each equals what evaluating the task alone gives, but wall_s, which is the
/// unit's. Results are byte-identical whatever runs beside it and whatever the thread count.
/// With `exchanges`, each task's messages too, as the exchanges.csv of a run folder.
std::vector<std::vector<EvaluationResult>> evaluate_unit(const std::vector<EvaluationTask>& unit, const std::string& log_path,
                                                         const std::string& revision, int threads = 1,
                                                         std::vector<std::string>* exchanges = nullptr);
/// One task alone: evaluate_unit of a unit of one.
std::vector<EvaluationResult> evaluate(const EvaluationTask& task, const std::string& log_path, const std::string& revision,
                                       int threads = 1);

}  // namespace cmcl::eval
