#pragma once
/// The evaluation of a suite (paper Sec. V-E): its tasks, resumable in a folder, on parallel
/// workers, optionally one shard of them; and the merge of several such folders.

#include "cmcl/eval/experiment.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cmcl::eval {

struct SuiteSpec {
  std::string suite;            ///< "paper", a folder or an index.yaml
  std::string paper_suite_dir;  ///< where "paper" is
  std::string output_dir;       ///< evaluations/, logs/ and results.csv
  std::vector<localization::MethodId> methods = localization::MethodId::all();
  int repeats = 5;
  std::vector<SweepPoint> points{SweepPoint{}};  ///< every task at each (--set, --sweep)
  bool quick = false;                            ///< one scenario per environment, one repeat
  int jobs = 1;                                  ///< parallel evaluations
  int threads = 1;                               ///< weighting threads per filter
  int shard_index = 0;                           ///< this part of ...
  int shard_count = 1;                           ///< ... so many disjoint parts
  std::string revision;                          ///< recorded in every row
  /// The most evaluations a run plans: more are refused before any scenario is read, with the count.
  std::size_t max_evaluations = 100000;
};

struct SuiteProgress {
  std::size_t tasks = 0;            ///< of this run (this shard)
  std::size_t already_done = 0;     ///< found complete in the folder
  std::size_t done = 0;             ///< finished by this run so far
  std::string last;                 ///< key of the task finished last
  std::vector<std::string> redone;  ///< why each broken evaluation file found is done again
};

/// An exclusive lock on an output folder (`DIR/.lock`, flock), held while a suite or a merge
/// writes it; the kernel drops it when the process ends, however it ends. A second writer gets
/// cmcl::InputError naming the process that holds it.
class SuiteLock {
 public:
  explicit SuiteLock(const std::filesystem::path& dir);
  ~SuiteLock();
  SuiteLock(const SuiteLock&) = delete;
  SuiteLock& operator=(const SuiteLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

/// Runs the suite's tasks that are not done yet (each scenario's sensor data recorded once into
/// logs/, per distinct scenario fingerprint, so points that change only the filters or the
/// exchange share a log), one results file per task in evaluations/, then results.csv of all its
/// tasks (write_results_csv; the tables and figures are report::write_report's). `progress` is
/// called once before the first task and after each one.
/// Returns the results of all the tasks.
std::vector<EvaluationResult> run_suite(const SuiteSpec& spec, const std::function<void(const SuiteProgress&)>& progress = {});

/// Every result stored under `dir`/evaluations, each file checked (read_evaluation_file); throws
/// cmcl::InputError when it has none or a file is broken.
std::vector<EvaluationResult> stored_results(const std::string& dir);

/// Combines the evaluations of several output folders into `output_dir` (one file per task, so it
/// resumes like any other) and writes its results.csv. Throws cmcl::InputError on a broken file or an
/// evaluation found in two inputs. Returns the combined results.
std::vector<EvaluationResult> merge_suites(const std::vector<std::string>& inputs, const std::string& output_dir);

/// Runs work(i) for i in [0, n) on `jobs` threads, taking items in order; the first exception
/// stops the rest and is rethrown.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& work);

}  // namespace cmcl::eval
