#include "cmcl/report/teams.hpp"

#include "cmcl/report/tables.hpp"
#include "cmcl/report/statistics.hpp"
#include "cmcl/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace cmcl::report {
namespace {

/// One evaluation of a team: its delocalized robots and its network.
struct TeamRun {
  int delocalized = 0, localized = 0;
  const eval::RobotSummary* any = nullptr;  ///< a row of it: the network columns are the run's
};

/// Sums over the team runs of one (team size, point, method).
struct TeamCell {
  int runs = 0, team_successes = 0, robots = 0, robot_successes = 0;
  double load_bps = 0.0, bytes = 0.0, dropped = 0.0, queue_delay_max_s = 0.0;
  void add(const TeamRun& t) {
    ++runs;
    team_successes += t.localized == t.delocalized;
    robots += t.delocalized, robot_successes += t.localized;
    load_bps += t.any->network_load_bps;
    bytes += static_cast<double>(t.any->network_bytes);
    dropped += static_cast<double>(t.any->network_dropped);
    queue_delay_max_s = std::max(queue_delay_max_s, t.any->queue_delay_max_s.value_or(0.0));
  }
  double team_rate() const { return static_cast<double>(team_successes) / runs; }
  double mean_load_bps() const { return load_bps / runs; }
};

/// (team size, point label, method)
using CellKey = std::tuple<std::size_t, std::string, std::string>;

/// The team runs (rows of one task; a robot is the team's when it was delocalized), by cell.
std::map<CellKey, TeamCell> team_cells(const std::vector<eval::EvaluationResult>& results) {
  std::map<std::string, std::pair<CellKey, TeamRun>> runs;
  for (const auto& r : results) {
    auto& [key, run] = runs[r.task.key()];
    key = {r.summary.team_robots, eval::point_label(r.task.point), std::string(r.task.method.name())};
    if (!run.any) run.any = &r.summary;
    if (!r.summary.delocalized_at_s) continue;
    ++run.delocalized;
    run.localized += r.summary.metrics.success;
  }
  std::map<CellKey, TeamCell> cells;
  for (const auto& [task, entry] : runs) {
    if (entry.second.delocalized > 0) cells[entry.first].add(entry.second);
  }
  return cells;
}

}  // namespace

std::optional<std::pair<std::string, std::map<std::string, double>>> swept_setting(const std::vector<eval::EvaluationResult>& results) {
  std::optional<std::size_t> varying;
  for (const auto& r : results) {
    const eval::SweepPoint& first = results.front().task.point;
    for (std::size_t i = 0; i < r.task.point.size() && i < first.size(); ++i) {
      if (r.task.point[i].value == first[i].value) continue;
      if (varying && *varying != i) return std::nullopt;
      varying = i;
    }
  }
  if (!varying) return std::nullopt;
  std::map<std::string, double> values;
  for (const auto& r : results) {
    const std::string& text = r.task.point[*varying].value;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') return std::nullopt;
    values[eval::point_label(r.task.point)] = v;
  }
  return std::pair{results.front().task.point[*varying].key, values};
}

namespace {

/// Team success (Wilson 95 % bars) or mean network load against `x_of` of each cell, one line per
/// method.
cv::Mat team_figure(const std::map<CellKey, TeamCell>& cells, const std::string& title, const std::string& x_label,
                    const std::function<double(const CellKey&)>& x_of, bool load, bool x_log) {
  render::LineChart chart;
  chart.title = title;
  chart.x_label = x_label;
  chart.y_label = load ? "mean network load, kbit/s (log scale; MCL sends nothing)" : "team success (every delocalized robot localized)";
  if (!load) chart.y_range = std::pair{0.0, 1.0};
  chart.y_log = load;  // naive's load is a hundred times the others
  chart.x_log = x_log;
  std::map<std::string, std::vector<std::pair<double, const TeamCell*>>> lines;
  for (const auto& [key, cell] : cells) lines[std::get<2>(key)].emplace_back(x_of(key), &cell);
  for (const auto id : localization::MethodId::all()) {
    const auto it = lines.find(std::string(id.name()));
    if (it == lines.end()) continue;
    auto& points = it->second;
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    render::LineSeries s;
    s.name = it->first;
    for (const auto& [x, c] : points) {
      s.x.push_back(x);
      if (load) {
        s.y.push_back(c->mean_load_bps() / 1000.0);
        continue;
      }
      const Interval ci = wilson_interval(c->team_successes, c->runs);
      s.y.push_back(c->team_rate());
      s.y_lo.push_back(ci.lo);
      s.y_hi.push_back(ci.hi);
    }
    chart.series.push_back(std::move(s));
  }
  return render::line_chart(chart, {800, 520});
}

/// The two figures of `cells` side by side: team success and network load against x.
cv::Mat success_and_load(const std::map<CellKey, TeamCell>& cells, const std::string& what, const std::string& x_label,
                         const std::function<double(const CellKey&)>& x_of, bool x_log) {
  cv::Mat both;
  cv::hconcat(team_figure(cells, "Team success against " + what, x_label, x_of, false, x_log),
              team_figure(cells, "Network load against " + what, x_label, x_of, true, x_log), both);
  return both;
}

}  // namespace

bool has_teams(const std::vector<eval::EvaluationResult>& results) {
  std::map<std::string, int> delocalized;
  for (const auto& r : results) {
    if (r.summary.team_robots > 2) return true;
    if (r.summary.delocalized_at_s && ++delocalized[r.task.key()] > 1) return true;
  }
  return false;
}

std::string team_markdown(const std::vector<eval::EvaluationResult>& results) {
  std::string out =
      "## Per team size, point and method\n\nA run's team is its delocalized robots; the team succeeds when every one of them "
      "is localized (docs/metrics.md). Robot success pools the delocalized robots of all runs. Success with its Wilson 95 % "
      "interval; the network's mean load over the run (all messages of the team on the shared link), messages lost or stale per "
      "run, and the longest queue delay of any run.\n\n"
      "| robots | point | method | runs | delocalized robots | robot success | team success | load kbit/s | kB per run | dropped per "
      "run | longest queue delay s |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto cells = team_cells(results);
  const auto points = points_of(results);
  std::map<std::size_t, int> sizes;
  for (const auto& [key, cell] : cells) ++sizes[std::get<0>(key)];
  for (const auto& [size, unused] : sizes) {
    for (const auto& p : points) {
      for (const auto& m : methods_of(results)) {
        const auto it = cells.find({size, p, m});
        if (it == cells.end()) continue;
        const TeamCell& c = it->second;
        out += "| " + std::to_string(size) + " | " + (p.empty() ? "-" : p) + " | " + m + " | " + std::to_string(c.runs) + " | " +
               std::to_string(c.robots) + " | " + rate_text(c.robot_successes, c.robots) + " | " + rate_text(c.team_successes, c.runs) +
               " | " + format_number("%.2f", c.mean_load_bps() / 1000.0) + " | " + format_number("%.1f", c.bytes / c.runs / 1000.0) +
               " | " + format_number("%.2f", c.dropped / c.runs) + " | " + format_number("%.3f", c.queue_delay_max_s) + " |\n";
      }
    }
  }
  return out;
}

cv::Mat team_size_figure(const std::vector<eval::EvaluationResult>& results) {
  return success_and_load(
      team_cells(results), "team size", "robots in the team", [](const CellKey& k) { return static_cast<double>(std::get<0>(k)); }, false);
}

std::optional<std::string> swept_key_file_name(const std::vector<eval::EvaluationResult>& results) {
  const auto swept = swept_setting(results);
  if (!swept) return std::nullopt;
  std::string file = swept->first;
  std::replace_if(
      file.begin(), file.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return "team_" + file + ".png";
}

cv::Mat team_sweep_figure(const std::vector<eval::EvaluationResult>& results) {
  const auto swept = swept_setting(results);
  if (!swept) throw std::invalid_argument("team_sweep_figure: the results sweep no one numeric setting");
  const std::string& key = swept->first;
  const std::map<std::string, double>& values = swept->second;
  const auto value = [&values](const CellKey& k) { return values.at(std::get<1>(k)); };
  const bool positive = std::all_of(values.begin(), values.end(), [](const auto& v) { return v.second > 0; });
  return success_and_load(team_cells(results), key, key + (positive ? " (log scale)" : ""), value, positive);
}

}  // namespace cmcl::report
