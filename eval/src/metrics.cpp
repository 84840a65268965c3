#include "cmcl/eval/metrics.hpp"

#include <cmath>

namespace cmcl::eval {

double position_error(const Sample& s) { return (s.truth.translation() - s.estimate.translation()).norm(); }

double heading_error(const Sample& s) { return std::abs(wrap_angle(s.truth.theta - s.estimate.theta)); }

bool within(const Sample& s, const Thresholds& th) { return position_error(s) < th.position_m && heading_error(s) < th.heading_rad; }

RobotMetrics compute_metrics(const std::vector<Sample>& samples, double t0_s, const Thresholds& th) {
  RobotMetrics m;
  m.t0_s = t0_s;
  if (samples.empty()) return m;
  const std::size_t n = samples.size();
  const double dt = n > 1 ? samples[1].t_s - samples[0].t_s : 0.0;
  const double t_end = samples.back().t_s;
  m.final_position_error_m = position_error(samples.back());
  m.final_heading_error_rad = heading_error(samples.back());

  // outside_after[k]: samples at or after k that are outside the thresholds.
  std::vector<std::size_t> outside_after(n + 1, 0);
  for (std::size_t k = n; k-- > 0;) outside_after[k] = outside_after[k + 1] + (within(samples[k], th) ? 0 : 1);

  double sum_pos = 0.0, sum_head = 0.0;
  std::size_t counted = 0;
  std::optional<std::size_t> converged;
  for (std::size_t k = 0; k < n; ++k) {
    if (samples[k].t_s < t0_s - 1e-9) continue;
    sum_pos += position_error(samples[k]);
    sum_head += heading_error(samples[k]);
    ++counted;
    // t_c: within now, and afterwards outside for at most 5 % of the remaining sequence.
    if (!converged && within(samples[k], th) &&
        static_cast<double>(outside_after[k]) * dt <= th.max_outside_fraction * (t_end - samples[k].t_s) + 1e-9) {
      converged = k;
    }
  }
  if (counted) {
    m.mean_position_error_m = sum_pos / static_cast<double>(counted);
    m.mean_heading_error_rad = sum_head / static_cast<double>(counted);
  }
  if (!converged) return m;
  const double t_c = samples[*converged].t_s;
  m.convergence_s = t_c - t0_s;
  m.success = t_c <= t0_s + th.converge_within_fraction * (t_end - t0_s) + 1e-9;
  double sq_pos = 0.0, sq_head = 0.0;
  for (std::size_t k = *converged; k < n; ++k) {
    sq_pos += std::pow(position_error(samples[k]), 2);
    sq_head += std::pow(heading_error(samples[k]), 2);
  }
  const double count = static_cast<double>(n - *converged);
  m.ate_position_m = std::sqrt(sq_pos / count);
  m.ate_heading_rad = std::sqrt(sq_head / count);
  return m;
}

std::vector<double> convergence_curve(const std::vector<std::vector<Sample>>& runs, const std::vector<double>& t0s,
                                      const std::vector<double>& taus, const Thresholds& th) {
  std::vector<double> curve(taus.size(), 0.0);
  if (runs.empty()) return curve;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto& samples = runs[r];
    if (samples.empty()) continue;
    std::size_t k = 0;
    for (std::size_t i = 0; i < taus.size(); ++i) {
      const double t = t0s[r] + taus[i];
      while (k + 1 < samples.size() && samples[k + 1].t_s <= t + 1e-9) ++k;
      curve[i] += within(samples[k], th) ? 1.0 : 0.0;
    }
  }
  for (double& c : curve) c /= static_cast<double>(runs.size());
  return curve;
}

}  // namespace cmcl::eval
