#include "cmcl/eval/suite.hpp"
#include "cmcl/eval/results_table.hpp"

#include "cmcl/eval/run_files.hpp"
#include "cmcl/core/csv.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <atomic>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

namespace cmcl::eval {
namespace fs = std::filesystem;
namespace {

/// Temporaries left by a writer that was killed (cmcl/output_file.hpp names them
/// ".NAME.partial-..."); only called under the folder's lock, so no live writer owns them. A
/// link is never followed, nor removed.
void remove_partial_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".") && name.find(".partial-") != std::string::npos && e.is_regular_file() && !e.is_symlink())
      fs::remove(e.path());
  }
}

/// The subfolder `dir` of an output folder, made when missing; an existing one must be a real
/// folder, not a link to one elsewhere (docs/reliability.md): results are written into the output
/// folder only.
void make_real_folder(const fs::path& dir) {
  std::error_code error;
  if (fs::is_symlink(fs::symlink_status(dir, error))) {
    throw cmcl::InputError(dir.string(), "-o", "is a symbolic link; cmcl writes only into real folders of the output folder");
  }
  fs::create_directories(dir);
  if (!fs::is_directory(fs::symlink_status(dir))) throw cmcl::InputError(dir.string(), "-o", "is not a folder");
}

/// The messages of an evaluation (the exchanges.csv of its run) in the output folder `dir`.
fs::path exchanges_file(const fs::path& dir, const EvaluationTask& t) { return dir / "exchanges" / (t.file_stem() + ".csv"); }

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw cmcl::InputError(file.string(), "", "cannot be read");
  return text.str();
}

/// DIR/exchanges.csv: every message of the evaluations `tasks` (those with a messages file), in
/// key order, after the evaluation's scenario, repeat and setting values (its method is the message's).
void write_exchanges_table(const fs::path& dir, std::vector<EvaluationTask> tasks) {
  std::sort(tasks.begin(), tasks.end(), [](const auto& a, const auto& b) { return a.key() < b.key(); });
  const std::vector<std::string> keys = tasks.empty() ? std::vector<std::string>{} : setting_keys(tasks.front().point);
  std::vector<std::string> header{"scenario", "repeat"};
  header.insert(header.end(), keys.begin(), keys.end());
  const auto columns = exchanges_columns();
  header.insert(header.end(), columns.begin(), columns.end());
  std::string out = csv::line(header);
  for (const auto& t : tasks) {
    const fs::path file = exchanges_file(dir, t);
    if (!fs::exists(file)) continue;
    std::vector<std::string> prefix{t.scenario, std::to_string(t.repeat)};
    for (const auto& s : t.point) prefix.push_back(s.value);
    bool first = true;
    for (const auto& [line, fields] : csv::parse(read_text(file), file.string())) {
      if (std::exchange(first, false)) {
        if (fields != columns) throw cmcl::InputError(file.string(), line, "", "expected the exchanges.csv header of this version");
        continue;
      }
      std::vector<std::string> row = prefix;
      row.insert(row.end(), fields.begin(), fields.end());
      out += csv::line(row);
    }
  }
  write_file(dir / "exchanges.csv", out);
}

}  // namespace

SuiteLock::SuiteLock(const std::filesystem::path& dir) : path_(dir / ".lock") {
  // Never through a link: a linked lock would have its target overwritten with the PID.
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw cmcl::InputError(path_.string(), "", std::string("cannot open the folder's lock: ") + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd_);
    throw cmcl::InputError(path_.string(), "", "the folder's lock is not a regular file");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream in(path_);
    std::string holder;
    std::getline(in, holder);
    ::close(fd_);
    throw cmcl::InputError(dir.string(), "",
                           "another cmcl eval (process " + (holder.empty() ? std::string("unknown") : holder) +
                               ") is writing this folder; wait for it or stop it");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    ::close(fd_);
    throw cmcl::WriteError(path_, std::strerror(errno));
  }
}

SuiteLock::~SuiteLock() { ::close(fd_); }  // the kernel releases the lock, also when the process dies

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
  // Every scenario is read at every point before anything is written.
  const auto files = suite_files(spec.suite, spec.paper_suite_dir);
  // Planned evaluations at most (quick and shards plan fewer): refused before reading the scenarios.
  const double planned = static_cast<double>(spec.points.size()) * static_cast<double>(files.size()) *
                         static_cast<double>(spec.methods.size()) * (spec.quick ? 1.0 : spec.repeats) / spec.shard_count;
  if (planned > static_cast<double>(spec.max_evaluations)) {
    throw cmcl::InputError("--set/--sweep", "",
                           std::to_string(spec.points.size()) + " points x " + std::to_string(files.size()) + " scenarios x " +
                               std::to_string(spec.methods.size()) + " methods x " + std::to_string(spec.quick ? 1 : spec.repeats) +
                               " repeats plan about " + std::to_string(static_cast<long long>(planned)) + " evaluations, more than " +
                               std::to_string(spec.max_evaluations) + " (--max-evaluations raises the limit)");
  }
  const auto tasks = make_tasks(files, spec.methods, spec.repeats, spec.quick, spec.shard_index, spec.shard_count, spec.points);
  const fs::path dir = spec.output_dir;
  fs::create_directories(dir);
  const SuiteLock lock(dir);
  make_real_folder(dir / "evaluations");
  make_real_folder(dir / "logs");
  make_real_folder(dir / "exchanges");
  for (const auto& d : {dir, dir / "evaluations", dir / "logs", dir / "exchanges"}) remove_partial_files(d);  // the report's too
  const auto result_file = [&](const EvaluationTask& t) { return dir / "evaluations" / (t.file_stem() + ".csv"); };
  // A file that does not check (cut, edited, of another version or task) is done again.
  std::vector<EvaluationTask> todo;
  std::vector<std::string> redone;
  for (const auto& t : tasks) {
    if (!fs::exists(result_file(t))) {
      todo.push_back(t);
      continue;
    }
    if (!fs::exists(exchanges_file(dir, t))) {
      redone.push_back(result_file(t).string() + ": its messages (" + exchanges_file(dir, t).string() + ") are missing");
      todo.push_back(t);
      continue;
    }
    try {
      read_evaluation_file(result_file(t).string(), t.key(), t.definition);
    } catch (const cmcl::InputError& e) {
      redone.push_back(e.what());
      todo.push_back(t);
    }
  }
  SuiteProgress state{tasks.size(), tasks.size() - todo.size(), 0, "", redone};
  if (progress) progress(state);

  // The sensor data of each scenario as simulated, recorded once.
  const auto log_of = [&](const EvaluationTask& t) {
    return (dir / "logs" / (fs::path(t.scenario_file).stem().string() + "-" + scenarios::fingerprint_text(t.fingerprint) + ".log"))
        .string();
  };
  std::vector<EvaluationTask> needed;
  std::set<std::string> logs;
  for (const auto& t : todo) {
    if (logs.insert(log_of(t)).second) needed.push_back(t);
  }
  parallel_for(needed.size(), spec.jobs, [&](std::size_t i) { record_log(needed[i], log_of(needed[i])); });

  // One replay per (scenario, repeat) for all its methods still to do.
  const auto units = evaluation_units(todo);
  std::mutex progress_mutex;
  parallel_for(units.size(), spec.jobs, [&](std::size_t i) {
    const auto& unit = units[i];
    std::vector<std::string> messages;
    const auto results = evaluate_unit(unit, log_of(unit.front()), spec.revision, spec.threads, &messages);
    for (std::size_t m = 0; m < unit.size(); ++m) {
      write_file(exchanges_file(dir, unit[m]), messages[m]);  // before the result, which marks the task done
      std::string text = results_csv_header(setting_keys(unit[m].point)) + "\n";
      for (const auto& r : results[m]) text += results_csv_row(r) + "\n";
      write_file(result_file(unit[m]), text);  // atomic and synced: a resume finds complete results or none
    }
    const std::lock_guard guard(progress_mutex);
    state.done += unit.size();
    state.last = unit.back().key();
    if (progress) progress(state);
  });

  // results.csv covers the tasks of this run (a shard covers its part only).
  std::vector<EvaluationResult> results;
  for (const auto& t : tasks) {
    auto rows = read_evaluation_file(result_file(t).string(), t.key(), t.definition);
    results.insert(results.end(), rows.begin(), rows.end());
  }
  write_results_csv(results, dir.string());
  write_exchanges_table(dir, tasks);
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
  ScenarioDefinitions definitions;
  for (const auto& f : files) {
    auto rows = read_evaluation_file(f.string());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].task.file_stem() != f.stem().string()) {
        throw cmcl::InputError(f.string(), static_cast<int>(i) + 2, "", "a row of evaluation " + rows[i].task.key() + ", not of this file");
      }
      definitions.check(rows[i], f.string());
    }
    all.insert(all.end(), rows.begin(), rows.end());
  }
  return all;
}

std::vector<EvaluationResult> merge_suites(const std::vector<std::string>& inputs, const std::string& output_dir) {
  const fs::path dir = output_dir;
  fs::create_directories(dir);
  const SuiteLock lock(dir);
  // Every evaluation comes from exactly one input: a task found twice is refused, not doubled.
  std::vector<EvaluationResult> all;
  std::map<std::string, std::string> source_of;
  std::map<std::string, std::string> by_task;
  std::set<fs::path> seen;
  ScenarioDefinitions definitions;
  for (const auto& in : inputs) {
    std::error_code ignored;
    if (!seen.insert(fs::weakly_canonical(in, ignored)).second) throw cmcl::InputError(in, "", "given twice");
    for (auto& r : stored_results(in)) {
      definitions.check(r, in);
      const std::string key = r.task.key();
      const auto [it, fresh] = source_of.try_emplace(key, in);
      if (!fresh && it->second != in) {
        throw cmcl::InputError(in, "", "evaluation " + key + " is also in " + it->second + ": merge disjoint outputs (e.g. --shard parts)");
      }
      auto& text = by_task[key];
      if (text.empty()) text = results_csv_header(setting_keys(r.task.point)) + "\n";
      text += results_csv_row(r) + "\n";
      all.push_back(std::move(r));
    }
  }
  // Written only once every input has been read: a refused merge leaves the output as it was.
  std::map<std::string, std::string> messages_of;
  std::vector<EvaluationTask> tasks;
  for (const auto& r : all) {
    const auto [it, fresh] = messages_of.try_emplace(r.task.key());
    if (!fresh) continue;
    tasks.push_back(r.task);
    if (const fs::path f = exchanges_file(source_of.at(r.task.key()), r.task); fs::exists(f)) it->second = read_text(f);
  }
  make_real_folder(dir / "evaluations");
  make_real_folder(dir / "exchanges");
  for (const auto& [key, text] : by_task) write_file(dir / "evaluations" / (evaluation_file_stem(key) + ".csv"), text);
  for (const auto& t : tasks) {
    if (const auto& text = messages_of.at(t.key()); !text.empty()) write_file(exchanges_file(dir, t), text);
  }
  write_results_csv(all, dir.string());
  write_exchanges_table(dir, tasks);
  return all;
}

}  // namespace cmcl::eval
