#include "cmcl/eval/results_table.hpp"

#include "cmcl/core/csv.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

namespace cmcl::eval {

namespace {

using Value = SummaryField::Value;

std::uint64_t parse_fingerprint(const std::string& text) {
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw std::invalid_argument("expected 16 lower-case hex digits");
  return std::stoull(text, nullptr, 16);
}

// The evaluation's own columns: how to read each from a result and set it from CSV text.
#define CMCL_TASK_COLUMN(name, expression, assignment, varies)                                                                          \
  ResultColumn {                                                                                                                        \
    name, [](const EvaluationResult& r) -> Value { return expression; }, [](EvaluationResult& r, const std::string& t) { assignment; }, \
        nullptr, varies                                                                                                                 \
  }
const ResultColumn kTaskColumns[] = {
    CMCL_TASK_COLUMN("scenario", r.task.scenario, r.task.scenario = t, false),
    CMCL_TASK_COLUMN("environment", r.task.environment, r.task.environment = t, false),
    CMCL_TASK_COLUMN(
        "method", std::string(r.task.method.name()),
        {
          const auto method = localization::MethodId::parse(t);
          if (!method) throw std::invalid_argument("unknown method '" + t + "'");
          r.task.method = *method;
        },
        false),
    CMCL_TASK_COLUMN("scenario_fingerprint", scenarios::fingerprint_text(r.task.definition), r.task.definition = parse_fingerprint(t),
                     false),
    CMCL_TASK_COLUMN("repeat", std::to_string(r.task.repeat), r.task.repeat = std::stoi(t), false),
    CMCL_TASK_COLUMN("robot", r.summary.robot, r.summary.robot = t, false),
    CMCL_TASK_COLUMN("seed", std::to_string(r.seed), r.seed = std::stoull(t), false),
    CMCL_TASK_COLUMN("wall_s", r.wall_s, r.wall_s = std::stod(t), true),
    CMCL_TASK_COLUMN("revision", r.revision, r.revision = t, true),
};
#undef CMCL_TASK_COLUMN

/// The columns of the first results files come first, in their order; later fields follow in the
/// order of summary_fields().
constexpr std::string_view kFirstColumns[] = {"scenario",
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
                                              "within_per_second",
                                              "scenario_fingerprint"};

std::vector<ResultColumn> make_columns() {
  std::vector<ResultColumn> columns;
  const auto column_named = [](std::string_view name) {
    for (const auto& c : kTaskColumns) {
      if (c.name == name) return c;
    }
    for (const auto& f : summary_fields()) {
      if (f.name == name) return ResultColumn{f.name, nullptr, nullptr, &f, f.timing};
    }
    throw std::logic_error("results column " + std::string(name) + " has no field");
  };
  for (const auto name : kFirstColumns) columns.push_back(column_named(name));
  for (const auto& f : summary_fields()) {
    if (std::find(std::begin(kFirstColumns), std::end(kFirstColumns), f.name) == std::end(kFirstColumns)) {
      columns.push_back(column_named(f.name));
    }
  }
  return columns;
}

}  // namespace

std::span<const ResultColumn> result_columns() {
  static const std::vector<ResultColumn> columns = make_columns();
  return columns;
}

std::string csv_text(const Value& value) {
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

EvaluationResult without_timing(EvaluationResult result) {
  for (const auto& c : result_columns()) {
    if (c.varies && c.name != "revision") c.assign(result, "0");
  }
  return result;
}

std::string results_csv_header(const std::vector<std::string>& setting_keys) {
  std::vector<std::string> names;
  for (const auto& c : result_columns()) names.emplace_back(c.name);
  names.insert(names.end(), setting_keys.begin(), setting_keys.end());
  return csv::join(names);
}

std::vector<std::string> setting_keys(const SweepPoint& point) {
  std::vector<std::string> keys;
  for (const auto& s : point) keys.push_back(s.key);
  return keys;
}

std::string results_csv_row(const EvaluationResult& r) {
  std::vector<std::string> fields;
  for (const auto& c : result_columns()) fields.push_back(csv_text(c.value(r)));
  for (const auto& setting : r.task.point) fields.push_back(setting.value);
  return csv::join(fields);
}

std::vector<EvaluationResult> parse_results_csv(const std::string& text, const std::string& file) {
  const auto columns = result_columns();
  std::vector<EvaluationResult> out;
  std::vector<std::string> keys;  // of the setting columns, from the header
  for (const auto& [line, f] : csv::parse(text, file)) {
    if (!f.empty() && f.front() == "scenario") {
      const bool ours =
          f.size() >= columns.size() && std::equal(columns.begin(), columns.end(), f.begin(),
                                                   [](const ResultColumn& c, const std::string& name) { return c.name == name; });
      if (!ours) {
        throw cmcl::InputError(
            file, line, "",
            "expected the results header of this version (" + std::to_string(columns.size()) + " columns, then any setting columns)");
      }
      keys.assign(f.begin() + static_cast<std::ptrdiff_t>(columns.size()), f.end());
      continue;
    }
    if (f.size() != columns.size() + keys.size()) {
      throw cmcl::InputError(file, line, "",
                             "expected " + std::to_string(columns.size() + keys.size()) + " columns, got " + std::to_string(f.size()));
    }
    EvaluationResult r;
    for (std::size_t k = 0; k < keys.size(); ++k) r.task.point.push_back({keys[k], f[columns.size() + k]});
    for (std::size_t i = 0; i < columns.size(); ++i) {
      try {
        columns[i].assign(r, f[i]);
      } catch (const std::invalid_argument&) {
        throw cmcl::InputError(file, line, std::string(columns[i].name), "unreadable value '" + f[i] + "'");
      } catch (const std::out_of_range&) {
        throw cmcl::InputError(file, line, std::string(columns[i].name), "value '" + f[i] + "' out of range");
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

void sort_results(std::vector<EvaluationResult>& results) {
  std::sort(results.begin(), results.end(),
            [](const auto& x, const auto& y) { return x.task.key() + x.summary.robot < y.task.key() + y.summary.robot; });
}

void write_results_csv(std::vector<EvaluationResult> results, const std::string& dir) {
  sort_results(results);
  // One set of setting columns: the points of one evaluation share their keys.
  const std::vector<std::string> keys = results.empty() ? std::vector<std::string>{} : setting_keys(results.front().task.point);
  std::string csv = results_csv_header(keys) + "\n";
  for (const auto& r : results) {
    if (setting_keys(r.task.point) != keys) {
      throw cmcl::InputError(dir, "",
                             "evaluations with different settings keys (" + point_label(r.task.point) + " beside " +
                                 point_label(results.front().task.point) + "): report them apart");
    }
    csv += results_csv_row(r) + "\n";
  }
  write_file(std::filesystem::path(dir) / "results.csv", csv);
}

std::vector<EvaluationResult> read_evaluation_file(const std::string& path, const std::string& key,
                                                   std::optional<std::uint64_t> definition) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cmcl::InputError(path, "", "cannot read the evaluation file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string header = results_csv_header();
  if (text.compare(0, header.size() + 1, header + "\n") != 0 && text.compare(0, header.size() + 1, header + ",") != 0) {
    throw cmcl::InputError(path, 1, "",
                           "expected the results header of this version (" + std::to_string(result_columns().size()) + " columns)");
  }
  auto rows = parse_results_csv(text, path);
  if (rows.empty()) throw cmcl::InputError(path, "", "no results rows");
  std::set<std::string> robots;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int line = static_cast<int>(i) + 2;
    if (!key.empty() && rows[i].task.key() != key) {
      throw cmcl::InputError(path, line, "", "a row of evaluation " + rows[i].task.key() + ", expected " + key);
    }
    if (definition && rows[i].task.definition != *definition) {
      throw cmcl::InputError(path, line, "scenario_fingerprint",
                             "a row of scenario " + scenarios::fingerprint_text(rows[i].task.definition) + ", expected " +
                                 scenarios::fingerprint_text(*definition) + ": the scenario has changed since");
    }
    if (!robots.insert(rows[i].summary.robot).second)
      throw cmcl::InputError(path, line, "robot", "robot " + rows[i].summary.robot + " twice");
  }
  return rows;
}

void ScenarioDefinitions::check(const EvaluationResult& r, const std::string& where) {
  const std::string label = point_label(r.task.point);
  const std::string scenario = r.task.scenario + (label.empty() ? "" : " at " + label);
  const auto [it, fresh] = seen_.try_emplace(scenario, r.task.definition, where);
  if (fresh || it->second.first == r.task.definition) return;
  throw cmcl::InputError(where, "scenario_fingerprint",
                         "evaluation " + r.task.key() + " is of scenario " + scenarios::fingerprint_text(r.task.definition) + ", but " +
                             it->second.second + " holds results of another scenario named " + scenario + " (" +
                             scenarios::fingerprint_text(it->second.first) + "): results of different scenarios are not merged");
}

}  // namespace cmcl::eval
