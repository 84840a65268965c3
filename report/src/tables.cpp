#include "cmcl/report/tables.hpp"
#include "cmcl/report/published.hpp"
#include "cmcl/core/random.hpp"

#include "cmcl/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace cmcl::report {
namespace {

struct Cell {
  int runs = 0;
  int successes = 0;
  double convergence_sum = 0.0;
  double ate_pos_sum = 0.0;
  double ate_head_sum = 0.0;
  std::size_t messages = 0;
  std::size_t bytes = 0;
  std::map<std::string, std::vector<int>> success_by_scenario;  ///< its runs' successes, per scenario
  double success_rate() const { return runs ? static_cast<double>(successes) / runs : NAN; }
};

struct Aggregate {
  std::vector<std::string> environments;
  std::vector<std::string> methods;
  std::map<std::pair<std::string, std::string>, Cell> cells;  ///< (method, environment)
};

Aggregate aggregate(const std::vector<eval::EvaluationResult>& results) {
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
    c.success_by_scenario[r.task.scenario].push_back(r.summary.metrics.success ? 1 : 0);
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
bool point_before(const eval::SweepPoint& a, const eval::SweepPoint& b) {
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

localization::MethodId method_named(const std::string& name) {
  const auto id = localization::MethodId::parse(name);
  if (!id) throw std::invalid_argument("not a method of the registry: " + name);
  return *id;
}

std::vector<std::string> methods_of(const std::vector<eval::EvaluationResult>& results) {
  std::set<std::string> present;
  for (const auto& r : results) present.insert(std::string(r.task.method.name()));
  std::vector<std::string> out;
  for (const auto id : localization::MethodId::all()) {
    if (present.count(std::string(id.name()))) out.push_back(std::string(id.name()));
  }
  return out;
}

std::vector<std::string> points_of(const std::vector<eval::EvaluationResult>& results) {
  std::vector<eval::SweepPoint> points;
  for (const auto& r : results) {
    if (std::find(points.begin(), points.end(), r.task.point) == points.end()) points.push_back(r.task.point);
  }
  std::sort(points.begin(), points.end(), point_before);
  std::vector<std::string> out;
  for (const auto& p : points) out.push_back(eval::point_label(p));
  return out;
}

std::string success_table_markdown(const std::vector<eval::EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  std::string out =
      "## Success rate (mean convergence time after t0, s)\n\nOurs with its Wilson 95 % interval, the 95 % bootstrap interval "
      "resampling whole scenarios in braces (a scenario's repeats share its sensor data, so they are not independent; 2000 "
      "resamplings, seeded), then the paper's Table III in brackets.\n\n| method |";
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
      std::vector<std::vector<int>> clusters;
      for (const auto& [scenario, successes] : c.success_by_scenario) clusters.push_back(successes);
      const Interval by_scenario = cluster_bootstrap_mean_interval(clusters, derive_seed(0, "bootstrap/cell/" + m + "/" + e));
      out += " " + rate_text(c.successes, c.runs) + format_number(" {%.0f-", 100.0 * by_scenario.lo) +
             format_number("%.0f}", 100.0 * by_scenario.hi);
      if (c.successes) out += format_number(" (%.1f)", c.convergence_sum / c.successes);
      out += " [" + std::to_string(c.runs) + " runs]";
      if (const auto paper = paper_success(method_named(m), e)) {
        out += format_number(" [paper %.1f%%", paper->success_pct);
        if (paper->convergence_s) out += format_number(" (%.1f)", *paper->convergence_s);
        out += "]";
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

namespace {

/// Success per unit, (scenario, repeat/robot), of one method's results.
using UnitSuccess = std::map<std::pair<std::string, std::string>, bool>;

/// Success per method and unit.
std::map<std::string, UnitSuccess> success_by_method(const std::vector<eval::EvaluationResult>& results) {
  std::map<std::string, UnitSuccess> success;
  for (const auto& r : results) {
    success[std::string(r.task.method.name())][{r.task.scenario, std::to_string(r.task.repeat) + "/" + r.summary.robot}] =
        r.summary.metrics.success;
  }
  return success;
}

/// Two sets of success compared on the units both hold.
struct Comparison {
  std::string first, second;
  std::size_t units = 0;
  int first_successes = 0, second_successes = 0;  ///< on the shared units
  int first_only = 0, second_only = 0;
  Interval bootstrap{NAN, NAN}, by_scenario{NAN, NAN};
  double p = 1.0;
  double difference_points() const { return 100.0 * (first_only - second_only) / static_cast<double>(units); }
};

Comparison compare(std::string first_name, std::string second_name, const UnitSuccess& first, const UnitSuccess& second,
                   const std::string& seed_name) {
  Comparison c{std::move(first_name), std::move(second_name)};
  std::vector<int> differences;
  std::map<std::string, std::vector<int>> of_scenario;
  for (const auto& [unit, a] : first) {
    const auto other = second.find(unit);
    if (other == second.end()) continue;
    c.first_successes += a, c.second_successes += other->second;
    differences.push_back(static_cast<int>(a) - static_cast<int>(other->second));
    of_scenario[unit.first].push_back(differences.back());
    c.first_only += differences.back() > 0;
    c.second_only += differences.back() < 0;
  }
  c.units = differences.size();
  if (c.units == 0) return c;
  const std::uint64_t seed = derive_seed(0, "bootstrap/" + seed_name);
  c.bootstrap = bootstrap_mean_interval(differences, seed);
  std::vector<std::vector<int>> clusters;
  for (auto& [scenario, d] : of_scenario) clusters.push_back(std::move(d));
  c.by_scenario = cluster_bootstrap_mean_interval(clusters, seed);
  c.p = mcnemar_exact_p(c.first_only, c.second_only);
  return c;
}

/// The difference, its two intervals, the discordant units and both p of a comparison, as table cells.
std::string comparison_cells(const Comparison& c, double holm) {
  return format_number("%+.1f", c.difference_points()) + " | " + format_number("[%+.1f, ", 100.0 * c.bootstrap.lo) +
         format_number("%+.1f]", 100.0 * c.bootstrap.hi) + " | " + format_number("[%+.1f, ", 100.0 * c.by_scenario.lo) +
         format_number("%+.1f]", 100.0 * c.by_scenario.hi) + " | " + std::to_string(c.first_only) + " | " + std::to_string(c.second_only) +
         " | " + format_number("%.3g", c.p) + " | " + format_number("%.3g", holm);
}

}  // namespace

std::string paired_comparisons_markdown(const std::vector<eval::EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  const auto success = success_by_method(results);
  std::vector<Comparison> comparisons;
  for (std::size_t i = 0; i < a.methods.size(); ++i) {
    for (std::size_t j = i + 1; j < a.methods.size(); ++j) {
      const auto& first = a.methods[i];
      const auto& second = a.methods[j];
      Comparison c = compare(first, second, success.at(first), success.at(second), first + "/" + second);
      if (c.units > 0) comparisons.push_back(std::move(c));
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
    const std::string verdict = holm[k] >= 0.05 ? "no difference shown" : (c.difference_points() > 0 ? c.first : c.second) + " better";
    out += "| " + c.first + " | " + c.second + " | " + std::to_string(c.units) + " | " + comparison_cells(c, holm[k]) + " | " + verdict +
           " |\n";
  }
  return out;
}

std::string against_markdown(const std::vector<eval::EvaluationResult>& results, const std::vector<eval::EvaluationResult>& reference,
                             const std::string& reference_name) {
  const auto ours = success_by_method(results), theirs = success_by_method(reference);
  std::vector<Comparison> comparisons;
  for (const auto& method : methods_of(results)) {
    const auto other = theirs.find(method);
    if (other == theirs.end()) continue;
    Comparison c = compare(method, method, ours.at(method), other->second, "against/" + method);
    if (c.units > 0) comparisons.push_back(std::move(c));
  }
  std::vector<double> p;
  for (const auto& c : comparisons) p.push_back(c.p);
  const std::vector<double> holm = holm_adjust(p);
  std::string out =
      "## Against " + reference_name +
      "\n\nEvery method against itself in the reference, on the (scenario, repeat, robot) units both hold: the success rates "
      "with their Wilson 95 % intervals, the difference (this folder minus the reference, points) with its 95 % bootstrap interval "
      "over the units and over whole scenarios, the discordant units, the exact McNemar p and the p adjusted by Holm's method over "
      "the " +
      std::to_string(comparisons.size()) +
      " methods.\n\n| method | units | this | reference | difference | 95 % interval | scenarios resampled | this only | reference "
      "only | p | p (Holm) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < comparisons.size(); ++k) {
    const Comparison& c = comparisons[k];
    const int units = static_cast<int>(c.units);
    out += "| " + c.first + " | " + std::to_string(c.units) + " | " + rate_text(c.first_successes, units) + " | " +
           rate_text(c.second_successes, units) + " | " + comparison_cells(c, holm[k]) + " |\n";
  }
  return out;
}

std::string bandwidth_markdown(const std::vector<eval::EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  std::string out = "## Bytes per message (encoded, header and checksum included)\n\n| method |";
  for (const auto& e : a.environments) out += " " + e + " |";
  out += " paper (10000 particles) |\n|---|";
  for (std::size_t i = 0; i <= a.environments.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& m : a.methods) {
    if (method_named(m).is_mcl()) continue;  // sends nothing
    out += "| " + m + " |";
    for (const auto& e : a.environments) {
      const auto it = a.cells.find({m, e});
      out += it == a.cells.end() || it->second.messages == 0
                 ? std::string(" - |")
                 : format_number(" %.0f B", static_cast<double>(it->second.bytes) / static_cast<double>(it->second.messages)) +
                       format_number(" (%.0f msgs) |", static_cast<double>(it->second.messages));
    }
    const auto paper = paper_bytes(method_named(m));
    out += " " + (paper ? paper->text : std::string("-")) + " |\n";
  }
  return out;
}

cv::Mat success_rate_figure(const std::vector<eval::EvaluationResult>& results) {
  // Fig. 7: success rate per environment and method.
  const Aggregate a = aggregate(results);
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
  return render::bar_chart(bars, {1000, 520});
}

cv::Mat convergence_figure(const std::vector<eval::EvaluationResult>& results) {
  const Aggregate a = aggregate(results);
  // Fig. 9: fraction of runs within the thresholds against time since the first message, per environment.
  std::vector<cv::Mat> panels;
  for (const auto& e : a.environments) {
    render::LineChart chart;
    chart.title = e;
    chart.x_label = "time since the first message, s";
    chart.y_label = "fraction within 0.3 m / 0.3 rad";
    chart.y_range = std::pair{0.0, 1.0};
    chart.x_range = std::pair{0.0, static_cast<double>(eval::kCurveSeconds)};
    chart.markers = false;
    for (const auto& m : a.methods) {
      render::LineSeries s;
      s.name = m;
      for (int tau = 0; tau <= eval::kCurveSeconds; ++tau) {
        int runs = 0, within_count = 0;
        for (const auto& r : results) {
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
  cv::Mat all;
  cv::hconcat(panels, all);
  return all;
}

}  // namespace cmcl::report
