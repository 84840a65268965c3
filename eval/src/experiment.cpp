#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/run_files.hpp"

#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/scenarios/suite_index.hpp"
#include "cmcl/core/input_error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace cmcl::eval {
namespace fs = std::filesystem;

std::string EvaluationTask::key() const {
  const std::string label = point_label(point);
  return (label.empty() ? "" : label + "__") + scenario + "__" + std::string(method.name()) + "__r" + std::to_string(repeat);
}

std::string evaluation_file_stem(const std::string& key) {
  // 255 bytes is the usual limit of a file name; ".csv" and the writer's temporary name come on top.
  constexpr std::size_t kMaxStem = 200, kKept = 180;
  if (key.size() <= kMaxStem) return key;
  return key.substr(0, kKept) + "~" + scenarios::fingerprint_text(scenarios::fnv1a(key));
}

std::string EvaluationTask::file_stem() const { return evaluation_file_stem(key()); }

namespace {

/// A folder's scenarios: those of its index.yaml when it has one (beside them may lie maps), else
/// its *.yaml files and, likewise, those of its subfolders.
void collect_folder(const fs::path& folder, std::vector<std::string>& files) {
  if (fs::is_regular_file(folder / "index.yaml")) {
    const auto listed = scenarios::read_suite_index((folder / "index.yaml").string());
    files.insert(files.end(), listed.begin(), listed.end());
    return;
  }
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(folder)) entries.push_back(entry.path());
  std::sort(entries.begin(), entries.end());
  for (const auto& path : entries) {
    if (fs::is_directory(path)) {
      collect_folder(path, files);
    } else if (fs::is_regular_file(path) && path.extension() == ".yaml") {
      files.push_back(path.string());
    }
  }
}

}  // namespace

std::vector<std::string> suite_files(const std::string& suite, const std::string& paper_suite_dir) {
  const fs::path root = suite == "paper" ? fs::path(paper_suite_dir) : fs::path(suite);
  std::vector<std::string> files;
  if (fs::is_regular_file(root)) {
    files = scenarios::read_suite_index(root.string());
  } else if (fs::is_directory(root)) {
    collect_folder(root, files);
  } else {
    throw cmcl::InputError(suite, "--suite", "expected 'paper', a folder of scenario files or an index.yaml");
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw cmcl::InputError(suite, "--suite", "no scenario files found");
  std::set<fs::path> seen;
  for (const auto& file : files) {
    if (!seen.insert(fs::weakly_canonical(file)).second)
      throw cmcl::InputError(file, "--suite", "the suite lists this scenario file twice");
  }
  return files;
}

std::vector<EvaluationTask> make_tasks(const std::vector<std::string>& files, const std::vector<localization::MethodId>& methods,
                                       int repeats, bool quick, int shard_index, int shard_count, const std::vector<SweepPoint>& points) {
  // What a task needs of its scenario, read once per file and scenario settings: points that
  // differ in the exchange only share it.
  struct Read {
    std::string name, environment;
    std::uint64_t fingerprint = 0, definition = 0;
  };
  std::map<std::pair<std::string, std::string>, Read> read;
  std::vector<EvaluationTask> shard;
  std::size_t unit = 0;  // the (point, scenario, repeat) units in order; a shard keeps whole units
  for (const auto& point : points) {
    exchange_config(point);  // checks the point's exchange settings
    std::set<std::string> environments_seen;
    std::map<std::string, std::string> file_named;  // evaluations are keyed by the scenario's name
    for (const auto& file : files) {
      const auto [it, fresh] = read.try_emplace({file, point_label(scenario_settings(point))});
      if (fresh) {
        const scenarios::Scenario s = load_scenario_at(file, point);
        // A CSV field and a table cell: a map's file name keeps only the characters of names.
        const std::string environment = !s.group.empty() ? s.group
                                        : s.environment == "env1" || s.environment == "env2" || s.environment == "env3"
                                            ? s.environment
                                            : scenarios::to_name(fs::path(s.map_path).stem().string());
        it->second = {s.name, environment, scenarios::scenario_fingerprint(s), scenarios::definition_fingerprint(s)};
      }
      const Read& s = it->second;
      if (const auto [named, fresh_name] = file_named.try_emplace(s.name, file); !fresh_name) {
        throw cmcl::InputError(file, "name",
                               "scenario '" + s.name + "' is also the name of " + named->second +
                                   (point_label(point).empty() ? "" : " at " + point_label(point)) +
                                   "; evaluations are named by their scenario: give each scenario of a suite its own name");
      }
      if (quick && !environments_seen.insert(s.environment).second) continue;
      const int r_count = quick ? 1 : repeats;
      for (const auto method : methods) {
        for (int r = 0; r < r_count; ++r) {
          if (static_cast<int>((unit + static_cast<std::size_t>(r)) % static_cast<std::size_t>(shard_count)) == shard_index) {
            shard.push_back({file, s.name, s.environment, method, r, point, s.fingerprint, s.definition});
          }
        }
      }
      unit += static_cast<std::size_t>(r_count);
    }
  }
  return shard;
}

std::vector<std::vector<EvaluationTask>> evaluation_units(const std::vector<EvaluationTask>& tasks) {
  std::vector<std::vector<EvaluationTask>> units;
  std::map<std::tuple<std::string, std::string, int>, std::size_t> unit_of;
  for (const auto& t : tasks) {
    const auto [it, fresh] = unit_of.try_emplace({point_label(t.point), t.scenario_file, t.repeat}, units.size());
    if (fresh) units.emplace_back();
    units[it->second].push_back(t);
  }
  return units;
}

void record_log(const EvaluationTask& task, const std::string& log_path) {
  if (fs::exists(log_path)) return;
  RunSpec spec;
  spec.scenario = load_scenario_at(task.scenario_file, task.point);
  spec.localize = false;
  spec.record_log = log_path;  // appears when complete, so an interrupted run resumes cleanly
  Run(std::move(spec)).execute();
}

void record_log(const std::string& scenario_file, const std::string& log_path) {
  EvaluationTask task;
  task.scenario_file = scenario_file;
  record_log(task, log_path);
}

std::vector<std::vector<EvaluationResult>> evaluate_unit(const std::vector<EvaluationTask>& unit, const std::string& log_path,
                                                         const std::string& revision, int threads, std::vector<std::string>* exchanges) {
  if (unit.empty()) return {};
  const EvaluationTask& first = unit.front();
  RunSpec spec;
  spec.scenario = load_scenario_at(first.scenario_file, first.point);
  spec.exchange = exchange_config(first.point);
  spec.methods.clear();
  for (const auto& task : unit) {
    if (task.scenario_file != first.scenario_file || task.repeat != first.repeat || task.point != first.point) {
      throw std::invalid_argument("evaluate_unit: tasks of different points, scenarios or repeats");
    }
    spec.methods.push_back(task.method);
  }
  spec.replay_log = log_path;
  spec.threads = threads;
  // Repeats differ in the localization seed only; the sensor data are the recorded ones.
  spec.seed = derive_seed(spec.scenario.seed, "repeat", static_cast<std::uint64_t>(first.repeat));
  Run run(std::move(spec));
  const std::vector<RunOutcome> outcomes = run.execute();
  std::vector<std::vector<EvaluationResult>> out(unit.size());
  for (std::size_t m = 0; m < unit.size(); ++m) {
    for (std::size_t i = 0; i < outcomes[m].robots.size(); ++i) {
      if (!scored(outcomes[m].robots[i], run.scenario().robots[i])) continue;
      out[m].push_back({unit[m], outcomes[m].seed, outcomes[m].robots[i], outcomes[m].wall_s, revision});
    }
    if (exchanges) exchanges->push_back(exchanges_csv(outcomes[m].exchanges, run.scenario().robots, unit[m].method));
  }
  return out;
}

std::vector<EvaluationResult> evaluate(const EvaluationTask& task, const std::string& log_path, const std::string& revision, int threads) {
  return evaluate_unit({task}, log_path, revision, threads).front();
}

}  // namespace cmcl::eval
