#include "cmcl/eval/report.hpp"
#include "cmcl/eval/results_table.hpp"
#include "cmcl/eval/team_report.hpp"
#include "cmcl/eval/resource_report.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/core/random.hpp"

#include "cmcl/render/plot.hpp"
#include "cmcl/render/video.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

namespace cmcl::eval {
namespace {

/// Paper Table III: success rate % and convergence time s; env3_real is its Env3 (real) column,
/// the group of scenarios/suites/env3_real.
struct PaperCell {
  double success_pct;
  double convergence_s;  ///< NaN where the paper has none
};
const std::map<std::string, std::map<std::string, PaperCell>> kPaperTable = {
    {"mcl", {{"env1", {17.8, 11.2}}, {"env2", {16.7, 7.8}}, {"env3", {0.0, NAN}}, {"env3_real", {0.0, NAN}}}},
    {"thinning", {{"env1", {51.1, 32.4}}, {"env2", {90.0, 24.5}}, {"env3", {100.0, 45.6}}, {"env3_real", {70.6, 43.8}}}},
    {"naive", {{"env1", {51.1, 29.7}}, {"env2", {90.0, 24.6}}, {"env3", {90.0, 53.1}}, {"env3_real", {76.5, 38.2}}}},
    {"fox", {{"env1", {46.7, 34.8}}, {"env2", {76.7, 17.4}}, {"env3", {10.0, 91.1}}, {"env3_real", {5.9, 39.5}}}},
    {"prorok", {{"env1", {40.0, 43.3}}, {"env2", {93.3, 18.3}}, {"env3", {95.0, 41.0}}, {"env3_real", {17.6, 27.5}}}},
    {"kmeans", {{"env1", {33.3, 51.9}}, {"env2", {70.0, 16.5}}, {"env3", {0.0, NAN}}, {"env3_real", {5.9, 39.9}}}},
    {"compresspp", {{"env1", {60.0, 34.2}}, {"env2", {100.0, 23.1}}, {"env3", {100.0, 47.9}}, {"env3_real", {88.2, 41.2}}}},
};
/// Paper's message sizes for 10000 particles (Sec. VI-B): bytes, and as the paper gives them.
struct PaperBytes {
  double bytes;
  const char* text;
};
const std::map<std::string, PaperBytes> kPaperBytes = {{"naive", {120000, "120 kB"}},
                                                       {"fox", {1000, "about 1 kB"}},
                                                       {"prorok", {256, "256 B"}},
                                                       {"kmeans", {192, "192 B"}},
                                                       {"compresspp", {512, "512 B"}}};

struct Cell {
  int runs = 0;
  int successes = 0;
  double convergence_sum = 0.0;
  double ate_pos_sum = 0.0;
  double ate_head_sum = 0.0;
  std::size_t messages = 0;
  std::size_t bytes = 0;
  double success_rate() const { return runs ? static_cast<double>(successes) / runs : NAN; }
};

struct Aggregate {
  std::vector<std::string> environments;
  std::vector<std::string> methods;
  std::map<std::pair<std::string, std::string>, Cell> cells;  ///< (method, environment)
};

Aggregate aggregate(const std::vector<EvaluationResult>& results) {
  Aggregate a;
  std::set<std::string> envs, methods;
  for (const auto& r : results) {
    const std::string m(r.task.method.name());
    envs.insert(r.task.environment);
    methods.insert(m);
    Cell& c = a.cells[{m, r.task.environment}];
    ++c.runs;
    c.messages += r.summary.exchanges;
    c.bytes += r.summary.bytes_total;
    if (r.summary.metrics.success) {
      ++c.successes;
      c.convergence_sum += r.summary.metrics.convergence_s.value_or(0.0);
      c.ate_pos_sum += r.summary.metrics.ate_position_m.value_or(0.0);
      c.ate_head_sum += r.summary.metrics.ate_heading_rad.value_or(0.0);
    }
  }
  a.environments.assign(envs.begin(), envs.end());
  for (const auto id : localization::MethodId::all()) {  // registry order, MCL first
    if (methods.count(std::string(id.name()))) a.methods.push_back(std::string(id.name()));
  }
  return a;
}

/// Whether point a comes before b: setting by setting, numbers by value, other text as text.
bool point_before(const SweepPoint& a, const SweepPoint& b) {
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].value == b[i].value) continue;
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a[i].value.c_str(), &end_a), y = std::strtod(b[i].value.c_str(), &end_b);
    if (*end_a == '\0' && *end_b == '\0' && x != y) return x < y;
    return a[i].value < b[i].value;
  }
  return a.size() < b.size();
}

}  // namespace

std::string format_number(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string rate_text(int successes, int runs) {
  const Interval ci = wilson_interval(successes, runs);
  return format_number("%.1f%%", 100.0 * successes / runs) + format_number(" [%.0f-", 100.0 * ci.lo) +
         format_number("%.0f]", 100.0 * ci.hi);
}

std::vector<std::string> methods_of(const std::vector<EvaluationResult>& results) {
  std::set<std::string> present;
  for (const auto& r : results) present.insert(std::string(r.task.method.name()));
  std::vector<std::string> out;
  for (const auto id : localization::MethodId::all()) {
    if (present.count(std::string(id.name()))) out.push_back(std::string(id.name()));
  }
  return out;
}

std::vector<std::string> points_of(const std::vector<EvaluationResult>& results) {
  std::vector<SweepPoint> points;
  for (const auto& r : results) {
    if (std::find(points.begin(), points.end(), r.task.point) == points.end()) points.push_back(r.task.point);
  }
  std::sort(points.begin(), points.end(), point_before);
  std::vector<std::string> out;
  for (const auto& p : points) out.push_back(point_label(p));
  return out;
}

std::optional<double> paper_success_pct(const std::string& method, const std::string& environment) {
  const auto m = kPaperTable.find(method);
  if (m == kPaperTable.end()) return std::nullopt;
  const auto e = m->second.find(environment);
  return e == m->second.end() ? std::nullopt : std::optional(e->second.success_pct);
}

std::optional<double> paper_bytes_per_message(const std::string& method) {
  const auto p = kPaperBytes.find(method);
  return p == kPaperBytes.end() ? std::nullopt : std::optional(p->second.bytes);
}

std::string success_table_markdown(const std::vector<EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  std::string out =
      "## Success rate (mean convergence time after t0, s)\n\nOurs with its Wilson 95 % interval, then the paper's Table III in "
      "brackets.\n\n| method |";
  for (const auto& e : a.environments) out += " " + e + " |";
  out += " average |\n|---|";
  for (std::size_t i = 0; i <= a.environments.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& m : a.methods) {
    out += "| " + m + " |";
    double sum = 0;
    int count = 0;
    for (const auto& e : a.environments) {
      const auto it = a.cells.find({m, e});
      if (it == a.cells.end() || it->second.runs == 0) {
        out += " - |";
        continue;
      }
      const Cell& c = it->second;
      out += " " + rate_text(c.successes, c.runs);
      if (c.successes) out += format_number(" (%.1f)", c.convergence_sum / c.successes);
      out += " [" + std::to_string(c.runs) + " runs]";
      if (const auto p = kPaperTable.find(m); p != kPaperTable.end()) {
        if (const auto pe = p->second.find(e); pe != p->second.end()) {
          out += format_number(" [paper %.1f%%", pe->second.success_pct);
          if (!std::isnan(pe->second.convergence_s)) out += format_number(" (%.1f)", pe->second.convergence_s);
          out += "]";
        }
      }
      out += " |";
      sum += c.success_rate();
      ++count;
    }
    out += count ? format_number(" %.1f%% |\n", 100.0 * sum / count) : " - |\n";
  }
  out += "\n## ATE after convergence (rad/m), successful runs\n\n| method |";
  for (const auto& e : a.environments) out += " " + e + " |";
  out += "\n|---|";
  for (std::size_t i = 0; i < a.environments.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& m : a.methods) {
    out += "| " + m + " |";
    for (const auto& e : a.environments) {
      const auto it = a.cells.find({m, e});
      if (it == a.cells.end() || it->second.successes == 0) {
        out += " - |";
      } else {
        const Cell& c = it->second;
        out += format_number(" %.3f", c.ate_head_sum / c.successes) + format_number("/%.3f |", c.ate_pos_sum / c.successes);
      }
    }
    out += "\n";
  }
  return out;
}

std::string paired_comparisons_markdown(const std::vector<EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  // Success per method and unit: (scenario, repeat, robot), the scenario first.
  std::map<std::string, std::map<std::pair<std::string, std::string>, bool>> success;
  for (const auto& r : results) {
    success[std::string(r.task.method.name())][{r.task.scenario, std::to_string(r.task.repeat) + "/" + r.summary.robot}] =
        r.summary.metrics.success;
  }
  struct Comparison {
    std::string first, second;
    std::size_t units = 0;
    int first_only = 0, second_only = 0;
    Interval bootstrap{NAN, NAN}, by_scenario{NAN, NAN};
    double p = 1.0;
  };
  std::vector<Comparison> comparisons;
  for (std::size_t i = 0; i < a.methods.size(); ++i) {
    for (std::size_t j = i + 1; j < a.methods.size(); ++j) {
      Comparison c{a.methods[i], a.methods[j]};
      std::vector<int> differences;
      std::map<std::string, std::vector<int>> of_scenario;
      for (const auto& [unit, first] : success[c.first]) {
        const auto other = success[c.second].find(unit);
        if (other == success[c.second].end()) continue;
        differences.push_back(static_cast<int>(first) - static_cast<int>(other->second));
        of_scenario[unit.first].push_back(differences.back());
        c.first_only += differences.back() > 0;
        c.second_only += differences.back() < 0;
      }
      c.units = differences.size();
      if (c.units == 0) continue;
      const std::uint64_t seed = derive_seed(0, "bootstrap/" + c.first + "/" + c.second);
      c.bootstrap = bootstrap_mean_interval(differences, seed);
      std::vector<std::vector<int>> clusters;
      for (auto& [scenario, d] : of_scenario) clusters.push_back(std::move(d));
      c.by_scenario = cluster_bootstrap_mean_interval(clusters, seed);
      c.p = mcnemar_exact_p(c.first_only, c.second_only);
      comparisons.push_back(std::move(c));
    }
  }
  std::vector<double> p;
  for (const auto& c : comparisons) p.push_back(c.p);
  const std::vector<double> holm = holm_adjust(p);
  std::string out =
      "## Paired comparisons (every scenario pooled)\n\nEach pair of methods on the (scenario, repeat, robot) units both ran: the "
      "difference in success rate (first minus second, points) with its 95 % bootstrap interval (2000 resamplings of the units, "
      "seeded), the same interval resampling whole scenarios (their repeats share the sensor data, so they are not independent), "
      "the discordant units, the exact McNemar p and the p adjusted by Holm's method over the " +
      std::to_string(comparisons.size()) +
      " comparisons. A method is called better only where the adjusted p is below 0.05; where the scenario interval contains 0 "
      "the difference may belong to a few scenarios.\n\n| first | second | units | difference | 95 % interval | scenarios resampled | "
      "first only | second only | p | p (Holm) | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < comparisons.size(); ++k) {
    const Comparison& c = comparisons[k];
    const double difference = 100.0 * (c.first_only - c.second_only) / static_cast<double>(c.units);
    const std::string verdict = holm[k] >= 0.05 ? "no difference shown" : (difference > 0 ? c.first : c.second) + " better";
    out += "| " + c.first + " | " + c.second + " | " + std::to_string(c.units) + " | " + format_number("%+.1f", difference) + " | " +
           format_number("[%+.1f, ", 100.0 * c.bootstrap.lo) + format_number("%+.1f]", 100.0 * c.bootstrap.hi) + " | " +
           format_number("[%+.1f, ", 100.0 * c.by_scenario.lo) + format_number("%+.1f]", 100.0 * c.by_scenario.hi) + " | " +
           std::to_string(c.first_only) + " | " + std::to_string(c.second_only) + " | " + format_number("%.3g", c.p) + " | " +
           format_number("%.3g", holm[k]) + " | " + verdict + " |\n";
  }
  return out;
}

std::string bandwidth_markdown(const std::vector<EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  std::string out = "## Bytes per message (encoded, header and checksum included)\n\n| method |";
  for (const auto& e : a.environments) out += " " + e + " |";
  out += " paper (10000 particles) |\n|---|";
  for (std::size_t i = 0; i <= a.environments.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& m : a.methods) {
    if (m == "mcl") continue;
    out += "| " + m + " |";
    for (const auto& e : a.environments) {
      const auto it = a.cells.find({m, e});
      out += it == a.cells.end() || it->second.messages == 0
                 ? std::string(" - |")
                 : format_number(" %.0f B", static_cast<double>(it->second.bytes) / static_cast<double>(it->second.messages)) +
                       format_number(" (%.0f msgs) |", static_cast<double>(it->second.messages));
    }
    const auto p = kPaperBytes.find(m);
    out += " " + (p == kPaperBytes.end() ? std::string("-") : std::string(p->second.text)) + " |\n";
  }
  return out;
}

void write_report(const std::vector<EvaluationResult>& results, const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  std::vector<EvaluationResult> sorted = results;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& x, const auto& y) { return x.task.key() + x.summary.robot < y.task.key() + y.summary.robot; });
  // One set of setting columns: the points of one evaluation share their keys.
  const std::vector<std::string> keys = sorted.empty() ? std::vector<std::string>{} : setting_keys(sorted.front().task.point);
  std::string csv = results_csv_header(keys) + "\n";
  for (const auto& r : sorted) {
    if (setting_keys(r.task.point) != keys) {
      throw cmcl::InputError(dir, "",
                             "evaluations with different settings keys (" + point_label(r.task.point) + " beside " +
                                 point_label(sorted.front().task.point) + "): report them apart");
    }
    csv += results_csv_row(r) + "\n";
  }
  write_file(d / "results.csv", csv);
  write_resource_report(sorted, dir);
  if (has_teams(sorted)) write_team_report(sorted, dir);
  // A sweep's tables are per point, in sweep.md; pooled over the points they would mean nothing.
  if (std::any_of(sorted.begin(), sorted.end(), [&](const auto& r) { return r.task.point != sorted.front().task.point; })) return;
  write_file(d / "table.md",
             "# Localization of the delocalized robot\n\n" + success_table_markdown(sorted) + "\n" + paired_comparisons_markdown(sorted));
  write_file(d / "bandwidth.md", "# Bandwidth\n\n" + bandwidth_markdown(sorted));

  // Fig. 7: success rate per environment and method.
  const Aggregate a = aggregate(sorted);
  render::BarChart bars;
  bars.title = "Success rate of the delocalized robot";
  bars.x_label = "environment";
  bars.y_label = "success rate";
  bars.groups = a.environments;
  bars.series = a.methods;
  for (const auto& m : a.methods) {
    std::vector<double> row;
    for (const auto& e : a.environments) {
      const auto it = a.cells.find({m, e});
      row.push_back(it == a.cells.end() ? NAN : it->second.success_rate());
    }
    bars.values.push_back(row);
  }
  render::save_png((d / "success_rate.png").string(), render::bar_chart(bars, {1000, 520}));

  // Fig. 9: fraction of runs within the thresholds against time since the first message, per environment.
  std::vector<cv::Mat> panels;
  for (const auto& e : a.environments) {
    render::LineChart chart;
    chart.title = e;
    chart.x_label = "time since the first message, s";
    chart.y_label = "fraction within 0.3 m / 0.3 rad";
    chart.y_range = std::pair{0.0, 1.0};
    chart.x_range = std::pair{0.0, static_cast<double>(kCurveSeconds)};
    chart.markers = false;
    for (const auto& m : a.methods) {
      render::LineSeries s;
      s.name = m;
      for (int tau = 0; tau <= kCurveSeconds; ++tau) {
        int runs = 0, within_count = 0;
        for (const auto& r : sorted) {
          if (r.task.environment != e || r.task.method.name() != m || r.summary.within_per_second.empty()) continue;
          ++runs;
          // A run that has ended counts as it was at its last sample.
          const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(tau), r.summary.within_per_second.size() - 1);
          within_count += r.summary.within_per_second[k] == '1';
        }
        s.x.push_back(tau);
        s.y.push_back(runs ? static_cast<double>(within_count) / runs : NAN);
      }
      chart.series.push_back(std::move(s));
    }
    panels.push_back(render::line_chart(chart, {560, 420}));
  }
  if (!panels.empty()) {
    cv::Mat all;
    cv::hconcat(panels, all);
    render::save_png((d / "convergence.png").string(), all);
  }
}

}  // namespace cmcl::eval
