#include "cmcl/localization/fidelity.hpp"

#include "cmcl/localization/kernel_thinning.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

namespace cmcl::localization {

MessageGeometry message_density(const ExchangeMessage& message) {
  return std::visit(
      []<class M>(const MethodPayload<M>& p) {
        if constexpr (requires { M::density(p.value); }) {
          return M::density(p.value);
        } else {
          return M::geometry(p.value);
        }
      },
      message.payload);
}

double hypotheses_mass_within(std::span<const Eigen::Vector2d> hypotheses, const Eigen::Vector2d& truth, double radius_m) {
  if (hypotheses.empty()) return 0.0;
  std::size_t inside = 0;
  for (const auto& h : hypotheses) inside += (h.cast<float>().cast<double>() - truth).norm() <= radius_m;
  return static_cast<double>(inside) / static_cast<double>(hypotheses.size());
}

double gaussian_disc_probability(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, const Eigen::Vector2d& centre,
                                 double radius_m) {
  // x = c + a z1 + b z2 with z standard normal and [a b] a Cholesky factor whose first column is
  // the axis of larger variance: exact in z1 (the disc cuts a chord of the line), a midpoint rule
  // over z2 in [-8, 8].
  Eigen::Vector2d c = mean - centre;
  Eigen::Matrix2d s = covariance;
  if (s(0, 0) < s(1, 1)) {
    std::swap(c.x(), c.y());
    std::swap(s(0, 0), s(1, 1));
  }
  const double l00 = std::sqrt(std::max(0.0, s(0, 0)));
  const double l10 = l00 > 0.0 ? s(1, 0) / l00 : 0.0;
  const double l11 = std::sqrt(std::max(0.0, s(1, 1) - l10 * l10));
  const Eigen::Vector2d a(l00, l10), b(0.0, l11);
  const double r2 = radius_m * radius_m;
  const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); };
  const auto chord = [&](const Eigen::Vector2d& q) {
    const double aa = a.squaredNorm(), ab = a.dot(q), cc = q.squaredNorm() - r2;
    if (aa < 1e-24) return cc <= 0.0 ? 1.0 : 0.0;
    const double disc = ab * ab - aa * cc;
    if (disc <= 0.0) return 0.0;
    const double root = std::sqrt(disc);
    return phi((-ab + root) / aa) - phi((-ab - root) / aa);
  };
  if (l11 < 1e-12) return chord(c);
  // The chord exists for z2 where the line's distance to the centre, n.c + (n.b) z2 with n the
  // unit normal of a, is at most r; over that interval z2 = m + h sin t removes the square-root
  // ends, and a midpoint rule in t is then accurate.
  const Eigen::Vector2d n = Eigen::Vector2d(-a.y(), a.x()) / a.norm();
  const double nc = n.dot(c), nb = n.dot(b);
  const double lo = std::max(-8.0, (-radius_m - nc) / nb), hi = std::min(8.0, (radius_m - nc) / nb);
  if (lo >= hi) return 0.0;
  const double m = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  constexpr int kNodes = 256;
  const double dt = std::numbers::pi / kNodes;
  double total = 0.0;
  for (int k = 0; k < kNodes; ++k) {
    const double t = -0.5 * std::numbers::pi + (k + 0.5) * dt, z = m + h * std::sin(t);
    total += std::exp(-0.5 * z * z) * chord(c + b * z) * h * std::cos(t) * dt;
  }
  return total / std::sqrt(2.0 * std::numbers::pi);
}

namespace {

/// Share of the box's area within the disc: the y-overlap integrated over x by a 256-point midpoint rule.
double box_share_in_disc(const MessageGeometry::Box& box, const Eigen::Vector2d& centre, double radius_m) {
  const Eigen::Vector2d size = box.max_m - box.min_m;
  if (size.x() <= 0.0 || size.y() <= 0.0) return (0.5 * (box.min_m + box.max_m) - centre).norm() <= radius_m ? 1.0 : 0.0;
  const double x0 = std::max(box.min_m.x(), centre.x() - radius_m), x1 = std::min(box.max_m.x(), centre.x() + radius_m);
  if (x0 >= x1) return 0.0;
  constexpr int kCells = 256;
  const double dx = (x1 - x0) / kCells;
  double area = 0.0;
  for (int k = 0; k < kCells; ++k) {
    const double u = x0 + (k + 0.5) * dx - centre.x();
    const double h = std::sqrt(std::max(0.0, radius_m * radius_m - u * u));
    area += std::max(0.0, std::min(box.max_m.y(), centre.y() + h) - std::max(box.min_m.y(), centre.y() - h)) * dx;
  }
  return area / (size.x() * size.y());
}

}  // namespace

double density_mass_within(const MessageGeometry& density, const Eigen::Vector2d& truth, double radius_m) {
  double mass = 0.0;
  if (!density.gaussians.empty()) {
    for (std::size_t k = 0; k < density.gaussians.size(); ++k) {
      const auto& g = density.gaussians[k];
      mass += density.weights[k] * gaussian_disc_probability(g.mean_m, g.covariance_m2, truth, radius_m);
    }
  } else if (!density.boxes.empty()) {
    for (std::size_t k = 0; k < density.boxes.size(); ++k)
      mass += density.weights[k] * box_share_in_disc(density.boxes[k], truth, radius_m);
  } else {
    // Equal weights (the point methods) by the count, so that naive's mass is the sender's to the bit.
    const bool equal = std::all_of(density.weights.begin(), density.weights.end(), [&](double w) { return w == density.weights.front(); });
    std::size_t inside = 0;
    for (std::size_t k = 0; k < density.points.size(); ++k) {
      if ((density.points[k] - truth).norm() > radius_m) continue;
      ++inside;
      mass += density.weights[k];
    }
    if (equal && !density.points.empty()) mass = static_cast<double>(inside) / static_cast<double>(density.points.size());
  }
  return mass;
}

namespace {

/// One side of an MMD: weighted elements of one kind (points are Gaussians of zero covariance).
struct Side {
  std::vector<Eigen::Vector2d> means;
  std::vector<Eigen::Matrix2d> covariances;  ///< Gaussians only
  std::vector<MessageGeometry::Box> boxes;   ///< boxes only
  std::vector<double> weights;               ///< sum to 1
  bool drawn = false;                        ///< equal-weight draws: its own term is a U-statistic
  bool points() const { return covariances.empty() && boxes.empty(); }
  std::size_t size() const { return weights.size(); }
};

Side side_of(const MessageGeometry& g) {
  Side s;
  s.weights = g.weights;
  if (!g.gaussians.empty()) {
    for (const auto& c : g.gaussians) s.means.push_back(c.mean_m), s.covariances.push_back(c.covariance_m2);
  } else if (!g.boxes.empty()) {
    s.boxes = g.boxes;
    for (const auto& b : g.boxes) s.means.push_back(0.5 * (b.min_m + b.max_m));
  } else {
    s.means = g.points;
  }
  return s;
}

/// kExactMmdElements draws of `s`'s elements by weight, with replacement.
Side drawn(const Side& s, Rng& rng) {
  std::vector<double> cumulative(s.size());
  double total = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) cumulative[i] = total += s.weights[i];
  Side out;
  out.drawn = true;
  for (std::size_t k = 0; k < kExactMmdElements; ++k) {
    const double u = rng.uniform01() * total;
    const auto i =
        std::min(static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()), s.size() - 1);
    out.means.push_back(s.means[i]);
    if (!s.covariances.empty()) out.covariances.push_back(s.covariances[i]);
    if (!s.boxes.empty()) out.boxes.push_back(s.boxes[i]);
  }
  out.weights.assign(kExactMmdElements, 1.0 / static_cast<double>(kExactMmdElements));
  return out;
}

/// E exp(-(x - y)^2 / lambda2) for x uniform on [a0, a1] and y uniform on [b0, b1] (a zero width is a point).
double interval_kernel(double a0, double a1, double b0, double b1, double lambda) {
  const double sqrt_pi = std::sqrt(std::numbers::pi);
  const double wa = a1 - a0, wb = b1 - b0;
  if (wa < 1e-9 && wb < 1e-9) {
    const double d = 0.5 * (a0 + a1 - b0 - b1);
    return std::exp(-d * d / (lambda * lambda));
  }
  if (wa < 1e-9 || wb < 1e-9) {
    const double y = wa < 1e-9 ? 0.5 * (a0 + a1) : 0.5 * (b0 + b1);
    const double lo = wa < 1e-9 ? b0 : a0, hi = wa < 1e-9 ? b1 : a1;
    return 0.5 * lambda * sqrt_pi * (std::erf((hi - y) / lambda) - std::erf((lo - y) / lambda)) / (hi - lo);
  }
  // F'' = k: F(u) = (lambda sqrt(pi) / 2) u erf(u / lambda) + (lambda^2 / 2) exp(-u^2 / lambda^2).
  const auto f = [&](double u) {
    return 0.5 * lambda * sqrt_pi * u * std::erf(u / lambda) + 0.5 * lambda * lambda * std::exp(-u * u / (lambda * lambda));
  };
  return (f(a1 - b0) - f(a0 - b0) - f(a1 - b1) + f(a0 - b1)) / (wa * wb);
}

/// E k(x, y) for x from element i of p and y from element j of q.
double element_kernel(const Side& p, std::size_t i, const Side& q, std::size_t j, double lambda2) {
  if (!p.boxes.empty() || !q.boxes.empty()) {
    // Boxes against boxes or points: the kernel and a box are products over the axes.
    const auto bounds = [](const Side& s, std::size_t k, int axis) {
      return s.boxes.empty() ? std::pair{s.means[k][axis], s.means[k][axis]} : std::pair{s.boxes[k].min_m[axis], s.boxes[k].max_m[axis]};
    };
    const double lambda = std::sqrt(lambda2);
    double out = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
      const auto [a0, a1] = bounds(p, i, axis);
      const auto [b0, b1] = bounds(q, j, axis);
      out *= interval_kernel(a0, a1, b0, b1, lambda);
    }
    return out;
  }
  // Gaussians (points: zero covariance): sqrt(det S / det(S + C)) exp(-d' (S + C)^-1 d / 2), S = lambda2 / 2 I.
  Eigen::Matrix2d c = Eigen::Matrix2d::Identity() * (0.5 * lambda2);
  if (!p.covariances.empty()) c += p.covariances[i];
  if (!q.covariances.empty()) c += q.covariances[j];
  const Eigen::Vector2d d = p.means[i] - q.means[j];
  return 0.5 * lambda2 / std::sqrt(c.determinant()) * std::exp(-0.5 * d.dot(c.inverse() * d));
}

PointSet2 rows_of(const std::vector<Eigen::Vector2d>& points) {
  PointSet2 m(static_cast<Eigen::Index>(points.size()), 2);
  for (std::size_t i = 0; i < points.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return m;
}

/// sum_i sum_j p_i q_j E k: the inner product of the two mean embeddings.
double inner(const Side& p, const Side& q, double lambda2) {
  if (p.points() && q.points()) return gaussian_kernel_mean(rows_of(p.means), p.weights, rows_of(q.means), q.weights, lambda2);
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) total += p.weights[i] * q.weights[j] * element_kernel(p, i, q, j, lambda2);
  }
  return total;
}

/// <s, s>; for draws the U-statistic, without the pairs of a draw with itself.
double self_inner(const Side& s, double lambda2) {
  const double v = s.points() ? gaussian_kernel_self_mean(rows_of(s.means), s.weights, lambda2) : inner(s, s, lambda2);
  if (!s.drawn) return v;
  const auto n = static_cast<double>(s.size());
  double diagonal = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) diagonal += element_kernel(s, i, s, i, lambda2);
  return (n * n * v - diagonal) / (n * (n - 1.0));
}

}  // namespace

double message_mmd(const MessageGeometry& density, std::span<const Eigen::Vector2d> hypotheses, double lambda2, Rng& rng) {
  Side p;
  p.means.assign(hypotheses.begin(), hypotheses.end());
  p.weights.assign(hypotheses.size(), 1.0 / static_cast<double>(std::max<std::size_t>(1, hypotheses.size())));
  Side q = side_of(density);
  if (p.size() == 0 || q.size() == 0) return 0.0;
  if (p.size() > kExactMmdElements) p = drawn(p, rng);
  if (q.size() > kExactMmdElements) q = drawn(q, rng);
  const double mmd2 = self_inner(p, lambda2) + self_inner(q, lambda2) - 2.0 * inner(p, q, lambda2);
  return std::sqrt(std::max(0.0, mmd2));
}

double pose_mass_near(const ParticleSet& particles, const Pose2& truth) {
  double near = 0.0, total = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    total += particles.weight[i];
    const bool close = std::hypot(particles.x[i] - truth.x, particles.y[i] - truth.y) <= kReceiverTruthRadiusM &&
                       std::abs(wrap_angle(particles.theta[i] - truth.theta)) <= kReceiverTruthAngleRad;
    if (close) near += particles.weight[i];
  }
  return total > 0.0 ? near / total : 0.0;
}

}  // namespace cmcl::localization
