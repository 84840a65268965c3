#include "cmcl/report/resources.hpp"

#include "cmcl/report/tables.hpp"
#include "cmcl/report/published.hpp"
#include "cmcl/report/statistics.hpp"
#include "cmcl/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace cmcl::report {
namespace {

/// Sums over the rows of one method at one point or in one environment.
struct Costs {
  int runs = 0, successes = 0;
  std::size_t messages = 0, bytes = 0;
  double elements = 0.0, compress_ms = 0.0, fuse_ms = 0.0, particles = 0.0;
  std::vector<double> update_ms_medians;
  void add(const eval::EvaluationResult& r) {
    const eval::RobotSummary& s = r.summary;
    ++runs;
    successes += s.metrics.success;
    messages += s.exchanges;
    bytes += s.bytes_total;
    elements += s.elements_per_message.value_or(0.0) * static_cast<double>(s.exchanges);
    compress_ms += s.compress_ms_total;
    fuse_ms += s.fuse_ms_total;
    if (s.update_ms_median) update_ms_medians.push_back(*s.update_ms_median);
    particles += s.particles_mean.value_or(NAN);
  }
  double particles_mean() const { return runs ? particles / runs : NAN; }
  double per_message(double total) const { return messages ? total / static_cast<double>(messages) : NAN; }
  double update_ms_median() const {
    if (update_ms_medians.empty()) return NAN;
    std::vector<double> v = update_ms_medians;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
};

std::map<std::pair<std::string, std::string>, Costs> by_point(const std::vector<eval::EvaluationResult>& results) {
  std::map<std::pair<std::string, std::string>, Costs> out;
  for (const auto& r : results) out[{eval::point_label(r.task.point), std::string(r.task.method.name())}].add(r);
  return out;
}

/// Success against a cost: one line per method through the points (in order of the cost), Wilson
/// 95 % bars, the paper's points where `paper_x` gives one. MCL only with `with_mcl` (it sends nothing).
cv::Mat tradeoff_figure(const std::vector<eval::EvaluationResult>& results, const std::string& title, const std::string& x_label,
                        double (*x_of)(const Costs&), std::optional<double> (*paper_x)(localization::MethodId), bool with_mcl = false) {
  const auto costs = by_point(results);
  render::LineChart chart;
  chart.title = title;
  chart.x_label = x_label;
  chart.y_label = "success rate of the scored robots";
  chart.y_range = std::pair{0.0, 1.0};
  chart.x_log = true;
  const auto methods = methods_of(results);
  for (const auto& m : methods) {
    if (method_named(m).is_mcl() && !with_mcl) continue;
    std::vector<std::pair<double, const Costs*>> line;
    for (const auto& [key, c] : costs) {
      if (key.second == m && std::isfinite(x_of(c)) && x_of(c) > 0) line.emplace_back(x_of(c), &c);
    }
    std::sort(line.begin(), line.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    render::LineSeries s;
    s.name = m;
    for (const auto& [x, c] : line) {
      const Interval ci = wilson_interval(c->successes, c->runs);
      s.x.push_back(x);
      s.y.push_back(static_cast<double>(c->successes) / c->runs);
      s.y_lo.push_back(ci.lo);
      s.y_hi.push_back(ci.hi);
    }
    const std::size_t series = chart.series.size();
    chart.series.push_back(std::move(s));
    // The paper's point: its mean success over Env1-3 (Table III) at its cost for 10000 particles.
    const auto px = paper_x ? paper_x(method_named(m)) : std::nullopt;
    double sum = 0;
    int count = 0;
    for (const char* e : {"env1", "env2", "env3"}) {
      if (const auto p = paper_success(method_named(m), e)) sum += p->success_pct / 100.0, ++count;
    }
    if (px && count) chart.marks.push_back({*px, sum / count, series});
  }
  chart.marks_label = "the paper (mean success over Env1-3, Table III)";
  return render::line_chart(chart, {1000, 620});
}

double bytes_per_message(const Costs& c) { return c.per_message(static_cast<double>(c.bytes)); }
double update_ms(const Costs& c) { return c.update_ms_median(); }
double compute_per_message(const Costs& c) { return c.per_message(c.compress_ms + c.fuse_ms); }
std::optional<double> paper_compute(localization::MethodId method) {
  const auto p = paper_runtime(method);
  return p ? std::optional(p->compress_ms + p->fuse_ms) : std::nullopt;
}
std::optional<double> paper_bytes_per_message(localization::MethodId method) {
  const auto p = paper_bytes(method);
  return p ? std::optional(p->bytes) : std::nullopt;
}

}  // namespace

std::string cost_markdown(const std::vector<eval::EvaluationResult>& results) {
  std::map<std::pair<std::string, std::string>, Costs> cells;
  std::set<std::string> environments;
  for (const auto& r : results) {
    cells[{std::string(r.task.method.name()), r.task.environment}].add(r);
    environments.insert(r.task.environment);
  }
  std::string out =
      "## Compute per message and per filter update, ms (wall time inside the loop)\n\n"
      "Per environment: compression and encoding on the sender / decoding and fusion on the receiver, the mean over the "
      "messages the scored robots received; then the median of the runs' median filter update (a correction and the "
      "predictions before it). The micro-benchmarks (bench/exchange_bench, docs/benchmarks.md) and the paper's Table IV "
      "(laptop) are for 10000 particles; env3 runs 2000. Timings vary with the machine and what else runs on it.\n\n| method |";
  for (const auto& e : environments) out += " " + e + " messages | " + e + " compress / fuse | " + e + " update |";
  out += " micro-benchmark compress / fuse | paper compress / fuse |\n|---|";
  for (std::size_t i = 0; i < 3 * environments.size() + 2; ++i) out += "---|";
  out += "\n";
  for (const auto& m : methods_of(results)) {
    out += "| " + m + " |";
    for (const auto& e : environments) {
      const auto it = cells.find({m, e});
      if (it == cells.end()) {
        out += " - | - | - |";
        continue;
      }
      const Costs& c = it->second;
      out += " " + std::to_string(c.messages) + " | " + format_number("%.2f", c.per_message(c.compress_ms)) + " / " +
             format_number("%.2f", c.per_message(c.fuse_ms)) + " | " + format_number("%.2f", c.update_ms_median()) + " |";
    }
    const auto micro = micro_benchmark(method_named(m));
    const auto paper = paper_runtime(method_named(m));
    out += micro ? " " + format_number("%.2f", micro->compress_ms) + " / " + format_number("%.2f", micro->fuse_ms) + " |" : " - |";
    out += paper ? " " + format_number("%.1f", paper->compress_ms) + " / " + format_number("%.1f", paper->fuse_ms) + " |\n" : " - |\n";
  }
  return out;
}

std::string sweep_markdown(const std::vector<eval::EvaluationResult>& results) {
  const auto costs = by_point(results);
  std::string out =
      "## Every point\n\nSuccess of the scored robots with its Wilson 95 % interval, then per message received: bytes "
      "(header and checksum included), payload elements and compute (compression plus fusion, ms, the mean); then per filter "
      "update its time (the median of the runs' medians, ms) and its particles (the runs' means; docs/metrics.md).\n\n| point | "
      "method | runs | success | 95 % interval | bytes | elements | compute ms | update ms | particles |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  const auto points = points_of(results);
  for (const auto& p : points) {
    for (const auto& m : methods_of(results)) {
      const auto it = costs.find({p, m});
      if (it == costs.end()) continue;
      const Costs& c = it->second;
      const Interval ci = wilson_interval(c.successes, c.runs);
      out += "| " + p + " | " + m + " | " + std::to_string(c.runs) + " | " + format_number("%.1f%%", 100.0 * c.successes / c.runs) + " | " +
             format_number("[%.0f-", 100.0 * ci.lo) + format_number("%.0f]", 100.0 * ci.hi) + " | " +
             format_number("%.0f", bytes_per_message(c)) + " | " + format_number("%.1f", c.per_message(c.elements)) + " | " +
             format_number("%.2f", compute_per_message(c)) + " | " + format_number("%.2f", c.update_ms_median()) + " | " +
             format_number("%.0f", c.particles_mean()) + " |\n";
    }
  }
  for (const auto& p : points) {
    std::vector<eval::EvaluationResult> at;
    std::copy_if(results.begin(), results.end(), std::back_inserter(at),
                 [&](const auto& r) { return eval::point_label(r.task.point) == p; });
    std::string table = success_table_markdown(at);
    // One level down: each point's tables are subsections.
    for (std::size_t k = 0; (k = table.find("## ", k)) != std::string::npos; k += 4) table.insert(k, "#");
    out += "\n## " + p + "\n\n" + table;
  }
  return out;
}

cv::Mat pareto_figure(const std::vector<eval::EvaluationResult>& results) {
  return tradeoff_figure(results, "Success against bandwidth", "bytes per message received (log scale)", bytes_per_message,
                         paper_bytes_per_message);
}

namespace {

/// The particle count after t0, second by second, the mean over each method's runs whose count
/// varies (KLD-sampling); nothing when no count varies.
std::optional<cv::Mat> particles_over_time(const std::vector<eval::EvaluationResult>& results) {
  render::LineChart chart;
  chart.title = "Particle count after t0 (KLD-sampling: the mean over the runs whose count varies)";
  chart.x_label = "seconds after t0";
  chart.y_label = "particles";
  chart.markers = false;
  for (const auto& m : methods_of(results)) {
    std::vector<double> sum, runs;
    for (const auto& r : results) {
      const eval::RobotSummary& s = r.summary;
      if (r.task.method.name() != m || !s.particles_mean || *s.particles_mean == static_cast<double>(s.particles_peak)) continue;
      std::istringstream counts(s.particles_per_second);
      std::size_t tau = 0;
      for (double n; counts >> n; ++tau) {
        if (tau == sum.size()) sum.push_back(0.0), runs.push_back(0.0);
        sum[tau] += n, runs[tau] += 1.0;
      }
    }
    if (sum.empty()) continue;
    render::LineSeries line;
    line.name = m;
    for (std::size_t tau = 0; tau < sum.size(); ++tau) line.x.push_back(static_cast<double>(tau)), line.y.push_back(sum[tau] / runs[tau]);
    chart.series.push_back(std::move(line));
  }
  if (chart.series.empty()) return std::nullopt;
  return render::line_chart(chart, {1000, 620});
}

}  // namespace

cv::Mat compute_figure(const std::vector<eval::EvaluationResult>& results) {
  cv::Mat figure = tradeoff_figure(results, "Success against the filter's compute",
                                   "filter update per step, ms (the median of the runs' medians, log scale)", update_ms, nullptr, true);
  if (const auto counts = particles_over_time(results)) cv::vconcat(figure, *counts, figure);
  return figure;
}

cv::Mat cost_figure(const std::vector<eval::EvaluationResult>& results) {
  return tradeoff_figure(results, "Success against compute", "compression + fusion per message, ms (log scale)", compute_per_message,
                         paper_compute);
}

}  // namespace cmcl::report
