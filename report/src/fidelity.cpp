#include "cmcl/report/fidelity.hpp"

#include "cmcl/render/plot.hpp"
#include "cmcl/report/statistics.hpp"
#include "cmcl/report/tables.hpp"
#include "cmcl/report/teams.hpp"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace cmcl::report {
namespace {

using Results = std::vector<eval::EvaluationResult>;

/// Sums over the rows of one (group, point, method).
struct Cell {
  int runs = 0, successes = 0;
  int scored = 0;  ///< rows with a received message scored against the truth
  double sender = 0.0, message = 0.0, mmd = 0.0;
  int with_after = 0;
  double after_1s = 0.0;
  /// The thinning law over the rows of exactly one message: those carrying the truth, and the
  /// sum and variance of 1 - (1 - w)^K.
  int single = 0, carried = 0;
  double law = 0.0, law_variance = 0.0;

  void add(const eval::EvaluationResult& r) {
    const eval::RobotSummary& s = r.summary;
    ++runs;
    successes += s.metrics.success;
    if (!s.message_truth_mass || !s.sender_truth_mass) return;
    ++scored;
    sender += *s.sender_truth_mass, message += *s.message_truth_mass, mmd += s.message_mmd.value_or(0.0);
    if (s.receiver_truth_mass_1s) ++with_after, after_1s += *s.receiver_truth_mass_1s;
    if (s.exchanges == 1 && s.elements_per_message) {
      const double p = 1.0 - std::pow(1.0 - *s.sender_truth_mass, *s.elements_per_message);
      ++single, carried += *s.message_truth_mass > 0.0;
      law += p, law_variance += p * (1.0 - p);
    }
  }
  static double mean(double total, int n) { return n ? total / n : NAN; }
};

using Key = std::tuple<std::string, std::string, std::string>;  ///< group, point, method

std::map<Key, Cell> cells_of(const Results& results) {
  std::map<Key, Cell> out;
  for (const auto& r : results) out[{r.task.environment, eval::point_label(r.task.point), std::string(r.task.method.name())}].add(r);
  return out;
}

std::vector<std::string> groups_of(const Results& results) {
  std::set<std::string> groups;
  for (const auto& r : results) groups.insert(r.task.environment);
  return {groups.begin(), groups.end()};
}

std::string point_name(const std::string& label) { return label.empty() ? "all" : label; }

/// The points' positions along x: the swept setting's values, else 1, 2, ...
struct Axis {
  std::string label;
  std::map<std::string, double> x;
  bool log = false;
};
Axis axis_of(const Results& results) {
  Axis a;
  const auto points = points_of(results);
  if (const auto swept = swept_setting(results); swept && points.size() > 1) {
    a.label = swept->first;
    a.x = swept->second;
    double lo = INFINITY, hi = 0.0;
    for (const auto& [p, v] : a.x) lo = std::min(lo, v), hi = std::max(hi, v);
    a.log = lo > 0.0 && hi / lo >= 8.0;
    if (a.log) a.label += " (log scale)";
    return a;
  }
  a.label = "sweep point";
  for (std::size_t i = 0; i < points.size(); ++i) a.x[points[i]] = static_cast<double>(i + 1);
  return a;
}

std::string number(double v, const char* format = "%.3f") { return std::isnan(v) ? "-" : format_number(format, v); }
std::string interval_text(const Interval& i, const char* format) { return "[" + number(i.lo, format) + ", " + number(i.hi, format) + "]"; }

/// One (point, scenario, repeat, robot) unit of every method.
using UnitKey = std::tuple<std::string, std::string, int, std::string>;

std::string paired_markdown(const Results& results) {
  std::map<UnitKey, std::map<std::string, const eval::EvaluationResult*>> units;
  for (const auto& r : results) {
    units[{eval::point_label(r.task.point), r.task.scenario, r.task.repeat, r.summary.robot}][std::string(r.task.method.name())] = &r;
  }
  struct Pairing {
    std::string group, point, method;
    std::map<std::string, std::vector<double>> mass, after;  // by scenario
    std::map<std::string, std::vector<int>> success;
    int units = 0, first_only = 0, second_only = 0;
  };
  // Per group and, with several groups, all of them pooled (" all" sorts first).
  const bool several = groups_of(results).size() > 1;
  std::map<std::tuple<std::string, std::string, std::string>, Pairing> pairings;
  for (const auto& [key, by_method] : units) {
    const auto cpp = by_method.find("compresspp");
    if (cpp == by_method.end()) continue;
    const eval::RobotSummary& c = cpp->second->summary;
    const std::string& scenario = std::get<1>(key);
    for (const auto& [method, row] : by_method) {
      if (method == "compresspp" || method == "mcl") continue;
      const eval::RobotSummary& o = row->summary;
      std::vector<std::string> groups{row->task.environment};
      if (several) groups.insert(groups.begin(), " all");
      for (const auto& group : groups) {
        Pairing& p = pairings[{group, std::get<0>(key), method}];
        p.group = group == " all" ? "all" : group, p.point = std::get<0>(key), p.method = method;
        ++p.units;
        if (c.message_truth_mass && o.message_truth_mass) p.mass[scenario].push_back(*c.message_truth_mass - *o.message_truth_mass);
        if (c.receiver_truth_mass_1s && o.receiver_truth_mass_1s) {
          p.after[scenario].push_back(*c.receiver_truth_mass_1s - *o.receiver_truth_mass_1s);
        }
        p.success[scenario].push_back(int(c.metrics.success) - int(o.metrics.success));
        p.first_only += c.metrics.success && !o.metrics.success, p.second_only += !c.metrics.success && o.metrics.success;
      }
    }
  }
  if (pairings.empty()) return "";
  std::vector<double> p_values;
  for (const auto& [key, p] : pairings) p_values.push_back(mcnemar_exact_p(p.first_only, p.second_only));
  const std::vector<double> holm = holm_adjust(p_values);
  const auto mean_and_interval = [](const auto& by_scenario, std::uint64_t seed, double scale, const char* format) {
    using T = typename std::decay_t<decltype(by_scenario)>::mapped_type::value_type;
    std::vector<std::vector<T>> clusters;
    double total = 0.0;
    std::size_t n = 0;
    for (const auto& [scenario, values] : by_scenario) {
      clusters.push_back(values);
      for (const T v : values) total += static_cast<double>(v), ++n;
    }
    if (n == 0) return std::string("-");
    const Interval i = cluster_bootstrap_mean_interval(std::span<const std::vector<T>>(clusters), seed);
    return number(scale * total / static_cast<double>(n), format) + " " + interval_text({scale * i.lo, scale * i.hi}, format);
  };
  std::string out =
      "## Compress++ against each method, paired\n\nPer group (all: every group pooled) and point, on the (scenario, repeat, robot) "
      "units both ran: the mean difference (Compress++ minus the other) of the message's truth mass, of the receiver's mass within "
      "0.3 m and 0.3 rad of its truth 1 s after the message, and of success (points), each with its 95 % bootstrap interval "
      "resampling whole scenarios (2000 resamplings, seeded); the discordant units and the exact McNemar p of success, adjusted by "
      "Holm's method over the " +
      std::to_string(pairings.size()) +
      " comparisons. An interval that excludes 0 is a difference measured; one that holds it is none shown.\n\n| group | point | "
      "method | units | truth mass of the message | receiver mass 1 s after | success, points | Compress++ only | other only | p "
      "(Holm) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::size_t k = 0;
  for (const auto& [key, p] : pairings) {
    const std::uint64_t seed = 0x5eed + k;
    out += "| " + p.group + " | " + point_name(p.point) + " | " + p.method + " | " + std::to_string(p.units) + " | " +
           mean_and_interval(p.mass, seed, 1.0, "%.4f") + " | " + mean_and_interval(p.after, seed, 1.0, "%.4f") + " | " +
           mean_and_interval(p.success, seed, 100.0, "%.1f") + " | " + std::to_string(p.first_only) + " | " +
           std::to_string(p.second_only) + " | " + number(holm[k], "%.3g") + " |\n";
    ++k;
  }
  return out;
}

/// Two rows of panels, one panel per group in each: `top` above `bottom`.
cv::Mat two_rows(const std::vector<cv::Mat>& top, const std::vector<cv::Mat>& bottom) {
  cv::Mat upper, lower, out;
  cv::hconcat(top, upper);
  cv::hconcat(bottom, lower);
  cv::vconcat(upper, lower, out);
  return out;
}

const cv::Size kPanel{560, 400};

/// Draws `chart` with ranges that always exist: y from 0 to a little above its largest value (at
/// most 1 for shares), x around a single point.
cv::Mat draw(render::LineChart chart, bool share) {
  double y_max = 0.0, x_lo = INFINITY, x_hi = -INFINITY;
  for (const auto& s : chart.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isnan(s.y[i])) y_max = std::max(y_max, s.y[i]);
      x_lo = std::min(x_lo, s.x[i]), x_hi = std::max(x_hi, s.x[i]);
    }
  }
  chart.y_range = std::pair{0.0, share ? 1.0 : std::max(0.05, 1.1 * y_max)};
  if (!(x_lo < x_hi)) {
    const double x = std::isfinite(x_lo) ? x_lo : 1.0;
    chart.x_log = false;
    chart.x_range = std::pair{x - 1.0, x + 1.0};
  }
  return render::line_chart(chart, kPanel);
}

/// One line per method of `value(cell)` against the points, in one group; without `with_mcl`
/// single-robot MCL keeps its place (its colour) with no points, so every panel colours a method alike.
render::LineChart method_lines(const Results& results, const std::map<Key, Cell>& cells, const Axis& axis, const std::string& group,
                               bool with_mcl, double (*value)(const Cell&), double (*lo)(const Cell&), double (*hi)(const Cell&)) {
  render::LineChart chart;
  chart.x_label = axis.label;
  chart.x_log = axis.log;
  for (const auto& method : methods_of(results)) {
    render::LineSeries s;
    s.name = method;
    if (!with_mcl && method == "mcl") {
      chart.series.push_back(std::move(s));
      continue;
    }
    for (const auto& point : points_of(results)) {
      const auto it = cells.find({group, point, method});
      if (it == cells.end()) continue;
      s.x.push_back(axis.x.at(point));
      s.y.push_back(value(it->second));
      if (lo) s.y_lo.push_back(lo(it->second)), s.y_hi.push_back(hi(it->second));
    }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

}  // namespace

bool has_fidelity(const Results& results) {
  return std::any_of(results.begin(), results.end(), [](const auto& r) { return r.summary.message_truth_mass.has_value(); });
}

std::string fidelity_markdown(const Results& results) {
  const auto cells = cells_of(results);
  const auto points = points_of(results);
  std::string out =
      "## Truth kept per message\n\nPer group (the environment column), method and point: the mean over the robots' received "
      "messages of the message's truth mass (its density within 0.5 m of the true position it is about), of the sender's (the "
      "share of the hypotheses it was compressed from), and of the message's MMD to those hypotheses (docs/metrics.md, "
      "\"Fidelity\"). A method that keeps its sender's truth has a message mass near the sender's.\n";
  for (const auto& group : groups_of(results)) {
    out += "\n### " + group + "\n\n| method |";
    for (const auto& p : points) out += " " + point_name(p) + " |";
    out += "\n|---|";
    for (std::size_t i = 0; i < points.size(); ++i) out += "---|";
    out += "\n";
    for (const auto& method : methods_of(results)) {
      if (method == "mcl") continue;
      out += "| " + method + " |";
      for (const auto& p : points) {
        const auto it = cells.find({group, p, method});
        if (it == cells.end() || it->second.scored == 0) {
          out += " - |";
          continue;
        }
        const Cell& c = it->second;
        out += " " + number(Cell::mean(c.message, c.scored)) + " of " + number(Cell::mean(c.sender, c.scored)) + ", MMD " +
               number(Cell::mean(c.mmd, c.scored)) + " |";
      }
      out += "\n";
    }
  }
  std::string law;
  for (const auto& [key, c] : cells) {
    if (std::get<2>(key) != "thinning" || c.single == 0) continue;
    const double sd = std::sqrt(c.law_variance), lo = c.law - 1.96 * sd, hi = c.law + 1.96 * sd;
    const bool within = c.carried >= lo && c.carried <= hi;
    law += "| " + std::get<0>(key) + " | " + point_name(std::get<1>(key)) + " | " + std::to_string(c.single) + " | " +
           std::to_string(c.carried) + " | " + number(c.law, "%.1f") + " [" + number(lo, "%.1f") + ", " + number(hi, "%.1f") + "] | " +
           (within ? "yes" : "**no**") + " |\n";
  }
  if (!law.empty()) {
    out +=
        "\n## The thinning law\n\nThinning sends K of the N hypotheses, so a message carries at least one within 0.5 m of the "
        "truth with probability about 1 - (1 - w)^K, w the sender's truth mass, K the points it sent. Over the thinning runs "
        "that received exactly one message: how many carried the truth, against the sum of 1 - (1 - w)^K with its 95 % binomial "
        "band (+-1.96 standard deviations).\n\n| group | point | messages | carrying the truth | expected [95 % band] | within "
        "|\n|---|---|---|---|---|---|\n" +
        law;
  }
  const std::string paired = paired_markdown(results);
  if (!paired.empty()) out += "\n" + paired;
  return out;
}

cv::Mat fidelity_figure(const Results& results) {
  const auto cells = cells_of(results);
  const Axis axis = axis_of(results);
  std::vector<cv::Mat> top, bottom;
  for (const auto& group : groups_of(results)) {
    auto chart = method_lines(
        results, cells, axis, group, false, [](const Cell& c) { return Cell::mean(c.message, c.scored); }, nullptr, nullptr);
    render::LineSeries sender;
    sender.name = "sender (hypotheses)";
    for (const auto& point : points_of(results)) {
      const auto it = cells.find({group, point, "thinning"});
      const auto any = it != cells.end() ? it : cells.find({group, point, "compresspp"});
      if (any == cells.end()) continue;
      sender.x.push_back(axis.x.at(point));
      sender.y.push_back(Cell::mean(any->second.sender, any->second.scored));
    }
    if (!sender.x.empty()) chart.series.push_back(std::move(sender));
    chart.title = group + ": truth mass of the message";
    chart.y_label = "mass within 0.5 m of the truth";
    top.push_back(draw(chart, false));

    render::LineChart law;
    law.title = group + ": thinning carrying the truth";
    law.x_label = axis.label;
    law.x_log = axis.log;
    law.y_label = "share of messages";
    render::LineSeries measured, expected;
    measured.name = "measured (Wilson 95 %)";
    expected.name = "1 - (1 - w)^K";
    for (const auto& point : points_of(results)) {
      const auto it = cells.find({group, point, "thinning"});
      if (it == cells.end() || it->second.single == 0) continue;
      const Cell& c = it->second;
      const Interval w = wilson_interval(c.carried, c.single);
      measured.x.push_back(axis.x.at(point)), measured.y.push_back(static_cast<double>(c.carried) / c.single);
      measured.y_lo.push_back(w.lo), measured.y_hi.push_back(w.hi);
      expected.x.push_back(axis.x.at(point)), expected.y.push_back(c.law / c.single);
    }
    if (!measured.x.empty()) law.series = {measured, expected};
    bottom.push_back(draw(law, true));
  }
  return two_rows(top, bottom);
}

cv::Mat fidelity_success_figure(const Results& results) {
  const auto cells = cells_of(results);
  const Axis axis = axis_of(results);
  std::vector<cv::Mat> top, bottom;
  for (const auto& group : groups_of(results)) {
    auto success = method_lines(
        results, cells, axis, group, true, [](const Cell& c) { return Cell::mean(c.successes, c.runs); },
        [](const Cell& c) { return wilson_interval(c.successes, c.runs).lo; },
        [](const Cell& c) { return wilson_interval(c.successes, c.runs).hi; });
    success.title = group + ": success";
    success.y_label = "success rate (Wilson 95 %)";
    top.push_back(draw(success, true));
    auto after = method_lines(
        results, cells, axis, group, false, [](const Cell& c) { return Cell::mean(c.after_1s, c.with_after); }, nullptr, nullptr);
    after.title = group + ": receiver 1 s after the message";
    after.y_label = "mass within 0.3 m, 0.3 rad of its truth";
    bottom.push_back(draw(after, true));
  }
  return two_rows(top, bottom);
}

}  // namespace cmcl::report
