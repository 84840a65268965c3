#include "cmcl/localization/clustering.hpp"

#include "cmcl/localization/pose.hpp"

#include <cmath>
#include <limits>

namespace cmcl::localization {

Eigen::Vector2d polar_from(const Eigen::Vector3f& centroid, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - centroid.head<2>().cast<double>();
  return {d.norm(), wrap_angle(std::atan2(d.y(), d.x()) - static_cast<double>(centroid.z()))};
}

ProrokPayload prorok_clusters(const ParticleSet& observer, std::span<const Eigen::Vector2d> hypotheses, int k,
                              double range_var_m2, double bearing_var_rad2) {
  std::vector<std::vector<std::size_t>> clusters(1);
  for (std::size_t i = 0; i < observer.size(); ++i) clusters[0].push_back(i);

  // Weighted mean and variance of one axis (0: x, 1: y) over a cluster.
  const auto axis_stats = [&](const std::vector<std::size_t>& c, int axis) {
    const auto& v = axis == 0 ? observer.x : observer.y;
    double w = 0, m = 0;
    for (std::size_t i : c) w += observer.weight[i], m += observer.weight[i] * v[i];
    if (!(w > 0.0)) return std::pair{0.0, 0.0};
    m /= w;
    double var = 0;
    for (std::size_t i : c) var += observer.weight[i] * (v[i] - m) * (v[i] - m);
    return std::pair{m, var / w};
  };

  // Split the cluster of largest single-axis variance at its weighted mean, K - 1 times.
  while (static_cast<int>(clusters.size()) < k) {
    double best_var = 0.0;
    std::size_t best = clusters.size();
    int best_axis = 0;
    double best_mean = 0.0;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      for (int axis = 0; axis < 2; ++axis) {
        const auto [mean, var] = axis_stats(clusters[c], axis);
        if (var > best_var) best_var = var, best = c, best_axis = axis, best_mean = mean;
      }
    }
    if (best == clusters.size()) break;  // every cluster is a single point
    std::vector<std::size_t> left, right;
    const auto& v = best_axis == 0 ? observer.x : observer.y;
    for (std::size_t i : clusters[best]) (v[i] < best_mean ? left : right).push_back(i);
    if (left.empty() || right.empty()) break;
    clusters[best] = std::move(left);
    clusters.insert(clusters.begin() + static_cast<std::ptrdiff_t>(best) + 1, std::move(right));
  }

  ProrokPayload out;
  double total = 0.0;
  for (double w : observer.weight) total += w;
  for (const auto& c : clusters) {
    double w = 0, x = 0, y = 0, sc = 0, ss = 0;
    for (std::size_t i : c) {
      const double wi = observer.weight[i];
      w += wi, x += wi * observer.x[i], y += wi * observer.y[i];
      sc += wi * std::cos(observer.theta[i]), ss += wi * std::sin(observer.theta[i]);
    }
    if (!(w > 0.0)) continue;
    ProrokCluster pc;
    pc.centroid = Eigen::Vector3f(static_cast<float>(x / w), static_cast<float>(y / w), static_cast<float>(std::atan2(ss, sc)));
    pc.weight = static_cast<float>(w / total);
    // (range, bearing) of the cluster's hypotheses seen from its centroid.
    double mr = 0, mbc = 0, mbs = 0;
    std::vector<Eigen::Vector2d> polar;
    polar.reserve(c.size());
    for (std::size_t i : c) {
      polar.push_back(polar_from(pc.centroid, hypotheses[i]));
      mr += observer.weight[i] * polar.back().x();
      mbc += observer.weight[i] * std::cos(polar.back().y());
      mbs += observer.weight[i] * std::sin(polar.back().y());
    }
    mr /= w;
    const double mb = std::atan2(mbs, mbc);
    double vr = 0, vb = 0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double wi = observer.weight[c[j]];
      vr += wi * (polar[j].x() - mr) * (polar[j].x() - mr);
      const double db = wrap_angle(polar[j].y() - mb);
      vb += wi * db * db;
    }
    pc.mean = Eigen::Vector2f(static_cast<float>(mr), static_cast<float>(mb));
    pc.variance = Eigen::Vector2f(static_cast<float>(vr / w + range_var_m2), static_cast<float>(vb / w + bearing_var_rad2));
    out.clusters.push_back(pc);
  }
  return out;
}

KMeansPayload kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, Rng& rng) {
  KMeansPayload out;
  const std::size_t n = points.size();
  if (n == 0 || k < 1) return out;
  // k-means++ seeding: the first centre uniformly, each next with probability proportional to the
  // squared distance to the nearest centre so far; stop early when every point is a centre.
  std::vector<Eigen::Vector2d> centres{points[rng.uniform_index(n)]};
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      d2[i] = std::min(d2[i], (points[i] - centres.back()).squaredNorm());
      total += d2[i];
    }
    if (!(total > 0.0)) break;
    double u = rng.uniform01() * total;
    std::size_t pick = n - 1;
    for (std::size_t i = 0; i < n; ++i) {
      if (u < d2[i]) {
        pick = i;
        break;
      }
      u -= d2[i];
    }
    centres.push_back(points[pick]);
  }
  // Lloyd iterations; an empty cluster keeps its centre (and is dropped at the end if still empty).
  const std::size_t kc = centres.size();
  std::vector<std::size_t> label(n, 0);
  const auto assign = [&] {
    for (std::size_t i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < kc; ++c) {
        const double d = (points[i] - centres[c]).squaredNorm();
        if (d < best) best = d, label[i] = c;
      }
    }
  };
  for (int it = 0; it < iterations; ++it) {
    assign();
    std::vector<Eigen::Vector2d> sum(kc, Eigen::Vector2d::Zero());
    std::vector<std::size_t> count(kc, 0);
    for (std::size_t i = 0; i < n; ++i) sum[label[i]] += points[i], ++count[label[i]];
    for (std::size_t c = 0; c < kc; ++c) {
      if (count[c]) centres[c] = sum[c] / static_cast<double>(count[c]);
    }
  }
  assign();
  std::vector<Eigen::Vector2d> means(kc, Eigen::Vector2d::Zero());
  std::vector<std::size_t> counts(kc, 0);
  for (std::size_t i = 0; i < n; ++i) means[label[i]] += points[i], ++counts[label[i]];
  std::vector<Eigen::Matrix2d> covs(kc, Eigen::Matrix2d::Zero());
  for (std::size_t c = 0; c < kc; ++c) {
    if (counts[c]) means[c] /= static_cast<double>(counts[c]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = points[i] - means[label[i]];
    covs[label[i]] += d * d.transpose();
  }
  for (std::size_t c = 0; c < kc; ++c) {
    const std::size_t count = counts[c];
    if (count == 0) continue;
    const Eigen::Vector2d mean = means[c];
    const Eigen::Matrix2d cov = covs[c] / static_cast<double>(count);
    out.clusters.push_back({mean.cast<float>(), Eigen::Vector3f(static_cast<float>(cov(0, 0)), static_cast<float>(cov(0, 1)),
                                                                static_cast<float>(cov(1, 1))),
                            static_cast<float>(static_cast<double>(count) / static_cast<double>(n))});
  }
  return out;
}

}  // namespace cmcl::localization
