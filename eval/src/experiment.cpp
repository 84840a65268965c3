#include "cmcl/eval/experiment.hpp"

#include "cmcl/scenarios/scenario_io.hpp"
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

namespace {

/// The scenario files an index lists: "scenarios:" then "  - relative/path.yaml" lines.
void read_index(const fs::path& index, std::vector<std::string>& files) {
  std::ifstream in(index);
  for (std::string line; std::getline(in, line);) {
    const auto dash = line.find("- ");
    if (dash == std::string::npos || line.find_first_not_of(' ') != dash) continue;
    files.push_back((index.parent_path() / line.substr(dash + 2)).string());
  }
}

/// A folder's scenarios: those of its index.yaml when it has one (beside them may lie maps), else
/// its *.yaml files and, likewise, those of its subfolders.
void collect_folder(const fs::path& folder, std::vector<std::string>& files) {
  if (fs::is_regular_file(folder / "index.yaml")) return read_index(folder / "index.yaml", files);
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
    read_index(root, files);
  } else if (fs::is_directory(root)) {
    collect_folder(root, files);
  } else {
    throw cmcl::InputError(suite, "--suite", "expected 'paper', a folder of scenario files or an index.yaml");
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw cmcl::InputError(suite, "--suite", "no scenario files found");
  return files;
}

std::vector<EvaluationTask> make_tasks(const std::vector<std::string>& files, const std::vector<localization::MethodId>& methods,
                                       int repeats, bool quick, int shard_index, int shard_count, const std::vector<SweepPoint>& points) {
  // What a task needs of its scenario, read once per file and scenario settings: points that
  // differ in the exchange only share it.
  struct Read {
    std::string name, environment;
    std::uint64_t fingerprint = 0;
  };
  std::map<std::pair<std::string, std::string>, Read> read;
  std::vector<EvaluationTask> shard;
  std::size_t unit = 0;  // the (point, scenario, repeat) units in order; a shard keeps whole units
  for (const auto& point : points) {
    exchange_config(point);  // checks the point's exchange settings
    std::set<std::string> environments_seen;
    for (const auto& file : files) {
      const auto [it, fresh] = read.try_emplace({file, point_label(scenario_settings(point))});
      if (fresh) {
        const scenarios::Scenario s = load_scenario_at(file, point);
        // A CSV field and a table cell: a map's file name keeps only the characters of names.
        const std::string environment = !s.group.empty() ? s.group
                                        : s.environment == "env1" || s.environment == "env2" || s.environment == "env3"
                                            ? s.environment
                                            : scenarios::to_name(fs::path(s.map_path).stem().string());
        it->second = {s.name, environment, scenarios::scenario_fingerprint(s)};
      }
      const Read& s = it->second;
      if (quick && !environments_seen.insert(s.environment).second) continue;
      const int r_count = quick ? 1 : repeats;
      for (const auto method : methods) {
        for (int r = 0; r < r_count; ++r) {
          if (static_cast<int>((unit + static_cast<std::size_t>(r)) % static_cast<std::size_t>(shard_count)) == shard_index) {
            shard.push_back({file, s.name, s.environment, method, r, point, s.fingerprint});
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
                                                         const std::string& revision, int threads) {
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
  }
  return out;
}

std::vector<EvaluationResult> evaluate(const EvaluationTask& task, const std::string& log_path, const std::string& revision, int threads) {
  return evaluate_unit({task}, log_path, revision, threads).front();
}

namespace {

/// CSV text of a summary field: numbers as %.6g, nothing for none, booleans as 1 / 0.
std::string csv_text(const SummaryField::Value& value) {
  const auto number = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return std::string(b);
  };
  return std::visit(
      [&](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          return v ? "1" : "0";
        else if constexpr (std::is_same_v<T, std::size_t>)
          return std::to_string(v);
        else if constexpr (std::is_same_v<T, double>)
          return number(v);
        else if constexpr (std::is_same_v<T, std::optional<double>>)
          return v ? number(*v) : std::string();
        else
          return v;
      },
      value);
}

/// Columns before and after the summary's own: the task, and the run's timing and revision. The
/// columns of the first results files come first, in their order; later fields follow.
const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"scenario",
                                  "environment",
                                  "method",
                                  "repeat",
                                  "robot",
                                  "seed",
                                  "received_message",
                                  "success",
                                  "t0_s",
                                  "convergence_time_s",
                                  "ate_position_m",
                                  "ate_heading_rad",
                                  "mean_position_error_m",
                                  "final_position_error_m",
                                  "exchanges",
                                  "bytes_total",
                                  "wall_s",
                                  "revision",
                                  "within_per_second"};
    for (const auto& f : summary_fields()) {
      if (std::find(c.begin(), c.end(), f.name) == c.end()) c.emplace_back(f.name);
    }
    return c;
  }();
  return columns;
}

const SummaryField* field_named(const std::string& name) {
  for (const auto& f : summary_fields()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

}  // namespace

EvaluationResult without_timing(EvaluationResult result) {
  result.wall_s = 0.0;
  for (const auto& f : summary_fields()) {
    if (f.timing) f.set(result.summary, "0");
  }
  return result;
}

std::string results_csv_header(const std::vector<std::string>& setting_keys) {
  std::string out;
  for (const auto& c : csv_columns()) out += (out.empty() ? "" : ",") + c;
  for (const auto& key : setting_keys) out += "," + key;
  return out;
}

std::vector<std::string> setting_keys(const SweepPoint& point) {
  std::vector<std::string> keys;
  for (const auto& s : point) keys.push_back(s.key);
  return keys;
}

std::string results_csv_row(const EvaluationResult& r) {
  std::string out;
  for (const auto& c : csv_columns()) {
    std::string v;
    if (const SummaryField* f = field_named(c))
      v = csv_text(f->get(r.summary));
    else if (c == "scenario")
      v = r.task.scenario;
    else if (c == "environment")
      v = r.task.environment;
    else if (c == "method")
      v = r.task.method.name();
    else if (c == "repeat")
      v = std::to_string(r.task.repeat);
    else if (c == "robot")
      v = r.summary.robot;
    else if (c == "seed")
      v = std::to_string(r.seed);
    else if (c == "wall_s")
      v = csv_text(r.wall_s);
    else if (c == "revision")
      v = r.revision;
    out += (out.empty() ? "" : ",") + v;
  }
  for (const auto& setting : r.task.point) out += "," + setting.value;
  return out;
}

std::vector<EvaluationResult> parse_results_csv(const std::string& text, const std::string& file) {
  const auto& columns = csv_columns();
  std::vector<EvaluationResult> out;
  std::istringstream in(text);
  std::string line;
  int number_of_line = 0;
  std::vector<std::string> keys;  // of the setting columns, from the header
  const auto fields_of = [](const std::string& text_line) {
    std::vector<std::string> f;
    std::stringstream fs_(text_line);
    for (std::string x; std::getline(fs_, x, ',');) f.push_back(x);
    if (!text_line.empty() && text_line.back() == ',') f.push_back("");
    return f;
  };
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.empty()) continue;
    std::vector<std::string> f = fields_of(line);
    if (line.rfind("scenario,", 0) == 0) {
      if (f.size() < columns.size() || !std::equal(columns.begin(), columns.end(), f.begin())) {
        throw cmcl::InputError(
            file, number_of_line, "",
            "expected the results header of this version (" + std::to_string(columns.size()) + " columns, then any setting columns)");
      }
      keys.assign(f.begin() + static_cast<std::ptrdiff_t>(columns.size()), f.end());
      continue;
    }
    if (f.size() != columns.size() + keys.size()) {
      throw cmcl::InputError(file, number_of_line, "",
                             "expected " + std::to_string(columns.size() + keys.size()) + " columns, got " + std::to_string(f.size()));
    }
    EvaluationResult r;
    for (std::size_t k = 0; k < keys.size(); ++k) r.task.point.push_back({keys[k], f[columns.size() + k]});
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const std::string& c = columns[i];
      try {
        if (const SummaryField* field = field_named(c))
          field->set(r.summary, f[i]);
        else if (c == "scenario")
          r.task.scenario = f[i];
        else if (c == "environment")
          r.task.environment = f[i];
        else if (c == "repeat")
          r.task.repeat = std::stoi(f[i]);
        else if (c == "robot")
          r.summary.robot = f[i];
        else if (c == "seed")
          r.seed = std::stoull(f[i]);
        else if (c == "wall_s")
          r.wall_s = std::stod(f[i]);
        else if (c == "revision")
          r.revision = f[i];
        else if (c == "method") {
          const auto method = localization::MethodId::parse(f[i]);
          if (!method) throw std::invalid_argument("unknown method '" + f[i] + "'");
          r.task.method = *method;
        }
      } catch (const std::invalid_argument& e) {
        throw cmcl::InputError(file, number_of_line, c, "unreadable value '" + f[i] + "'");
      } catch (const std::out_of_range& e) {
        throw cmcl::InputError(file, number_of_line, c, "value '" + f[i] + "' out of range");
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<EvaluationResult> read_evaluation_file(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cmcl::InputError(path, "", "cannot read the evaluation file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string header = results_csv_header();
  if (text.compare(0, header.size() + 1, header + "\n") != 0 && text.compare(0, header.size() + 1, header + ",") != 0) {
    throw cmcl::InputError(path, 1, "",
                           "expected the results header of this version (" + std::to_string(csv_columns().size()) + " columns)");
  }
  auto rows = parse_results_csv(text, path);
  if (rows.empty()) throw cmcl::InputError(path, "", "no results rows");
  std::set<std::string> robots;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int line = static_cast<int>(i) + 2;
    if (!key.empty() && rows[i].task.key() != key) {
      throw cmcl::InputError(path, line, "", "a row of evaluation " + rows[i].task.key() + ", expected " + key);
    }
    if (!robots.insert(rows[i].summary.robot).second)
      throw cmcl::InputError(path, line, "robot", "robot " + rows[i].summary.robot + " twice");
  }
  return rows;
}

}  // namespace cmcl::eval
