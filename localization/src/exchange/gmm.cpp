#include "cmcl/localization/exchange/gmm.hpp"

#include "cmcl/localization/fast_exp.hpp"
#include "cmcl/localization/vector_clones.hpp"

#include <cmath>
#include <limits>

namespace cmcl::localization {
namespace {

/// One component during the fit: weight, mean and covariance (xx, xy, yy).
struct Component {
  double weight = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

/// Sufficient statistics of the points a component is responsible for.
struct Moments {
  double mass = 0.0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double xx = 0.0, xy = 0.0, yy = 0.0;  ///< sums of products about the origin
  void add(const Eigen::Vector2d& p, double r) {
    mass += r, sum += r * p;
    xx += r * p.x() * p.x(), xy += r * p.x() * p.y(), yy += r * p.y() * p.y();
  }
};

/// The M step: components from their moments, the floor on the diagonal; empty ones dropped.
std::vector<Component> maximise(const std::vector<Moments>& moments, double total, double floor_m2) {
  std::vector<Component> out;
  for (const Moments& m : moments) {
    if (!(m.mass > 1e-12 * total)) continue;
    Component c;
    c.weight = m.mass / total;
    c.mean = m.sum / m.mass;
    c.xx = std::max(m.xx / m.mass - c.mean.x() * c.mean.x(), 0.0) + floor_m2;
    c.yy = std::max(m.yy / m.mass - c.mean.y() * c.mean.y(), 0.0) + floor_m2;
    c.xy = m.xy / m.mass - c.mean.x() * c.mean.y();
    out.push_back(c);
  }
  return out;
}

/// log(w N(x_i; mu, Sigma)) + log(2 pi) for every point: `log_norm` = log w - log(det Sigma) / 2
/// and the inverse covariance (a, b, c) = (xx, xy, yy) of Sigma^-1. Element-wise (BM_Compress/gmm).
CMCL_VECTOR_CLONES void log_density_row(const double* xs, const double* ys, std::size_t n, double mx, double my, double log_norm, double a,
                                        double b, double c, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = xs[i] - mx, dy = ys[i] - my;
    out[i] = log_norm - 0.5 * (a * dx * dx + 2.0 * b * dx * dy + c * dy * dy);
  }
}

CMCL_VECTOR_CLONES void max_into(double* best, const double* row, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) best[i] = best[i] < row[i] ? row[i] : best[i];
}

/// row[i] = exp(row[i] - best[i]) (at least exp(kMinExponent)); sum[i] += row[i]. Three
/// element-wise loops, each vectorised.
CMCL_VECTOR_CLONES void exp_relative_row(double* row, const double* best, double* sum, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double d = row[i] - best[i];
    row[i] = d < fast_exp::kMinExponent ? fast_exp::kMinExponent : d;
  }
  for (std::size_t i = 0; i < n; ++i) row[i] = fast_exp::exp_core(row[i]);
  for (std::size_t i = 0; i < n; ++i) sum[i] += row[i];
}

/// The six sums of r[i] times 1, x, y, xx, xy, yy, each in four interleaved partial sums combined
/// as (s0 + s1) + (s2 + s3): one fixed order, so every instruction set gives the same bits, and
/// the four lanes vectorise (BM_Compress/gmm).
CMCL_VECTOR_CLONES void weighted_sums(const double* r, const double* const columns[5], std::size_t n, double out[6]) {
  double s[6][4] = {};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (std::size_t l = 0; l < 4; ++l) {
      const double w = r[i + l];
      s[0][l] += w;
      for (std::size_t c = 0; c < 5; ++c) s[c + 1][l] += w * columns[c][i + l];
    }
  }
  for (; i < n; ++i) {
    s[0][i % 4] += r[i];
    for (std::size_t c = 0; c < 5; ++c) s[c + 1][i % 4] += r[i] * columns[c][i];
  }
  for (std::size_t c = 0; c < 6; ++c) out[c] = (s[c][0] + s[c][1]) + (s[c][2] + s[c][3]);
}

/// Consecutive equal hypotheses (copies of one particle after resampling) as one weighted point.
void run_lengths(std::span<const Eigen::Vector2d> hypotheses, std::vector<Eigen::Vector2d>& points, std::vector<double>& counts) {
  for (const auto& h : hypotheses) {
    if (!points.empty() && points.back() == h) {
      counts.back() += 1.0;
    } else {
      points.push_back(h), counts.push_back(1.0);
    }
  }
}

}  // namespace

GaussianMixturePayload fit_gaussian_mixture(std::span<const Eigen::Vector2d> points, std::span<const double> counts,
                                            const Gmm::Config& config, Rng& rng) {
  GaussianMixturePayload out;
  const std::size_t n = points.size();
  if (n == 0 || config.k < 1) return out;
  double total = 0.0;
  for (double c : counts) total += c;

  // Start: the nearest k-means++ centre takes each point.
  const std::vector<Eigen::Vector2d> centres = kmeans_plus_plus(points, config.k, rng);
  std::vector<Moments> moments(centres.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < centres.size(); ++c) {
      const double d2 = (points[i] - centres[c]).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = c;
    }
    moments[best].add(points[i], counts[i]);
  }
  std::vector<Component> components = maximise(moments, total, config.covariance_floor_m2);

  // EM: responsibilities r_ik proportional to w_k N(x_i; mu_k, Sigma_k), computed in log space
  // relative to each point's largest term, one row of n per component.
  std::vector<double> xs(n), ys(n), xx(n), xy(n), yy(n), best(n), sum(n), terms;
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = points[i].x(), ys[i] = points[i].y();
    xx[i] = xs[i] * xs[i], xy[i] = xs[i] * ys[i], yy[i] = ys[i] * ys[i];
  }
  const double* const columns[5] = {xs.data(), ys.data(), xx.data(), xy.data(), yy.data()};
  for (int iteration = 0; iteration < config.iterations && !components.empty(); ++iteration) {
    const std::size_t k = components.size();
    terms.resize(k * n);
    for (std::size_t c = 0; c < k; ++c) {
      const Component& g = components[c];
      const double det = g.xx * g.yy - g.xy * g.xy;
      log_density_row(xs.data(), ys.data(), n, g.mean.x(), g.mean.y(), std::log(g.weight) - 0.5 * std::log(det), g.yy / det, -g.xy / det,
                      g.xx / det, terms.data() + c * n);
    }
    std::copy(terms.begin(), terms.begin() + static_cast<std::ptrdiff_t>(n), best.begin());
    for (std::size_t c = 1; c < k; ++c) max_into(best.data(), terms.data() + c * n, n);
    std::fill(sum.begin(), sum.end(), 0.0);
    for (std::size_t c = 0; c < k; ++c) exp_relative_row(terms.data() + c * n, best.data(), sum.data(), n);
    for (std::size_t i = 0; i < n; ++i) sum[i] = counts[i] / sum[i];  // now the scale of point i's responsibilities
    std::vector<Moments> next(k);
    for (std::size_t c = 0; c < k; ++c) {
      double* r = terms.data() + c * n;
      for (std::size_t i = 0; i < n; ++i) r[i] *= sum[i];
      double m[6];
      weighted_sums(r, columns, n, m);
      next[c] = {m[0], {m[1], m[2]}, m[3], m[4], m[5]};
    }
    components = maximise(next, total, config.covariance_floor_m2);
  }

  for (const Component& c : components) {
    out.clusters.push_back({c.mean.cast<float>(), Eigen::Vector3d(c.xx, c.xy, c.yy).cast<float>(), static_cast<float>(c.weight)});
  }
  return out;
}

GaussianMixturePayload Gmm::compress(const CompressInput& input, const Config& config, Rng& rng) {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> counts;
  run_lengths(input.hypotheses, points, counts);
  return fit_gaussian_mixture(points, counts, config, rng);
}

}  // namespace cmcl::localization
