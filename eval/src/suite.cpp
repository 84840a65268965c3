#include "cmcl/eval/suite.hpp"

#include "cmcl/eval/report.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/input_error.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace cmcl::eval {
namespace fs = std::filesystem;
namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& work) {
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        work(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

std::vector<EvaluationResult> run_suite(const SuiteSpec& spec, const std::function<void(const SuiteProgress&)>& progress) {
  const fs::path dir = spec.output_dir;
  fs::create_directories(dir / "evaluations");
  fs::create_directories(dir / "logs");
  const auto files = suite_files(spec.suite, spec.paper_suite_dir);
  const auto tasks = make_tasks(files, spec.methods, spec.repeats, spec.quick, spec.shard_index, spec.shard_count);
  const auto result_file = [&](const EvaluationTask& t) { return dir / "evaluations" / (t.key() + ".csv"); };
  std::vector<EvaluationTask> todo;
  for (const auto& t : tasks) {
    if (!fs::exists(result_file(t))) todo.push_back(t);
  }
  SuiteProgress state{tasks.size(), tasks.size() - todo.size(), 0, ""};
  if (progress) progress(state);

  // The sensor data of each scenario, recorded once.
  std::vector<std::string> needed;
  for (const auto& t : todo) {
    if (std::find(needed.begin(), needed.end(), t.scenario_file) == needed.end()) needed.push_back(t.scenario_file);
  }
  const auto log_of = [&](const std::string& file) { return (dir / "logs" / (fs::path(file).stem().string() + ".log")).string(); };
  parallel_for(needed.size(), spec.jobs, [&](std::size_t i) { record_log(needed[i], log_of(needed[i])); });

  std::mutex progress_mutex;
  parallel_for(todo.size(), spec.jobs, [&](std::size_t i) {
    const auto& task = todo[i];
    std::string text = results_csv_header() + "\n";
    for (const auto& r : evaluate(task, log_of(task.scenario_file), spec.revision, spec.threads)) text += results_csv_row(r) + "\n";
    const fs::path file = result_file(task);
    write_text_file(file.string() + ".partial", text);
    fs::rename(file.string() + ".partial", file);  // complete results only, for resuming
    const std::lock_guard lock(progress_mutex);
    ++state.done;
    state.last = task.key();
    if (progress) progress(state);
  });

  // The report covers the tasks of this run (a shard covers its part only).
  std::vector<EvaluationResult> results;
  for (const auto& t : tasks) {
    auto rows = parse_results_csv(slurp(result_file(t)), result_file(t).string());
    results.insert(results.end(), rows.begin(), rows.end());
  }
  write_report(results, dir.string());
  return results;
}

std::vector<EvaluationResult> stored_results(const std::string& dir) {
  const fs::path folder = fs::path(dir) / "evaluations";
  if (!fs::is_directory(folder)) throw cmcl::InputError(dir, "", "no evaluations folder: not an output of cmcl eval");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() == ".csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<EvaluationResult> all;
  for (const auto& f : files) {
    auto rows = parse_results_csv(slurp(f), f.string());
    all.insert(all.end(), rows.begin(), rows.end());
  }
  return all;
}

std::vector<EvaluationResult> merge_suites(const std::vector<std::string>& inputs, const std::string& output_dir) {
  const fs::path dir = output_dir;
  fs::create_directories(dir / "evaluations");
  std::vector<EvaluationResult> all;
  for (const auto& in : inputs) {
    for (auto& r : stored_results(in)) all.push_back(std::move(r));
  }
  std::map<std::string, std::string> by_task;
  for (const auto& r : all) {
    auto& text = by_task[r.task.key()];
    if (text.empty()) text = results_csv_header() + "\n";
    text += results_csv_row(r) + "\n";
  }
  for (const auto& [key, text] : by_task) write_text_file(dir / "evaluations" / (key + ".csv"), text);
  write_report(all, dir.string());
  return all;
}

}  // namespace cmcl::eval
