#include "cmcl/localization/exchange/prorok.hpp"

#include "cmcl/localization/pose.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace cmcl::localization {

Eigen::Vector2d polar_from(const Eigen::Vector3f& centroid, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - centroid.head<2>().cast<double>();
  return {d.norm(), wrap_angle(std::atan2(d.y(), d.x()) - static_cast<double>(centroid.z()))};
}

ProrokPayload prorok_clusters(const ParticleSet& observer, std::span<const Eigen::Vector2d> hypotheses, int k, double range_var_m2,
                              double bearing_var_rad2) {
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

  // Split the cluster of largest single-axis variance at its weighted mean, K - 1 times. A
  // cluster's statistics are kept until it is split: only the two new halves are computed.
  using AxisStats = std::array<std::pair<double, double>, 2>;
  const auto cluster_stats = [&](const std::vector<std::size_t>& c) { return AxisStats{axis_stats(c, 0), axis_stats(c, 1)}; };
  std::vector<AxisStats> stats{cluster_stats(clusters[0])};
  while (static_cast<int>(clusters.size()) < k) {
    double best_var = 0.0;
    std::size_t best = clusters.size();
    int best_axis = 0;
    double best_mean = 0.0;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      for (int axis = 0; axis < 2; ++axis) {
        const auto [mean, var] = stats[c][static_cast<std::size_t>(axis)];
        if (var > best_var) best_var = var, best = c, best_axis = axis, best_mean = mean;
      }
    }
    if (best == clusters.size()) break;  // every cluster is a single point
    std::vector<std::size_t> left, right;
    const auto& v = best_axis == 0 ? observer.x : observer.y;
    for (std::size_t i : clusters[best]) (v[i] < best_mean ? left : right).push_back(i);
    if (left.empty() || right.empty()) break;
    const auto at = static_cast<std::ptrdiff_t>(best) + 1;
    stats[best] = cluster_stats(left);
    stats.insert(stats.begin() + at, cluster_stats(right));
    clusters[best] = std::move(left);
    clusters.insert(clusters.begin() + at, std::move(right));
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

ProrokPayload Prorok::compress(const CompressInput& input, const Config& config, Rng&) {
  return prorok_clusters(input.resampled, input.hypotheses, config.k, input.noise.range_variance_m2(input.range_m),
                         input.noise.bearing_variance_rad2());
}

std::vector<double> Prorok::likelihood(const Payload& payload, const ParticleSet& receiver, double) {
  // A cluster whose range term alone exceeds the cutoff contributes < exp(-cutoff / 2) of its
  // peak: skipped.
  std::vector<double> factor(receiver.size());
  for (std::size_t i = 0; i < receiver.size(); ++i) {
    double f = 0.0;
    for (const auto& c : payload.clusters) {
      const double vr = c.variance.x(), vb = c.variance.y();
      const double dx = receiver.x[i] - c.centroid.x(), dy = receiver.y[i] - c.centroid.y();
      const double dr = std::sqrt(dx * dx + dy * dy) - c.mean.x();
      if (dr * dr / vr > kGaussianCutoff) continue;
      const double db = wrap_angle(std::atan2(dy, dx) - c.centroid.z() - c.mean.y());
      f += c.weight * std::exp(-0.5 * (dr * dr / vr + db * db / vb)) / (2.0 * std::numbers::pi * std::sqrt(vr * vb));
    }
    factor[i] = f;
  }
  return factor;
}

std::optional<Eigen::Vector2d> Prorok::sample_proposal(const Payload& payload, double, Rng& rng) {
  if (payload.clusters.empty()) return std::nullopt;
  const auto& clusters = payload.clusters;
  const auto& c = clusters[pick_by_weight(
      clusters.size(), [&](std::size_t i) { return double(clusters[i].weight); }, rng)];
  const double rho = c.mean.x() + std::sqrt(c.variance.x()) * rng.normal();
  const double beta = c.mean.y() + std::sqrt(c.variance.y()) * rng.normal();
  const double a = c.centroid.z() + beta;
  return c.centroid.head<2>().cast<double>() + rho * Eigen::Vector2d(std::cos(a), std::sin(a));
}

MessageGeometry Prorok::geometry(const Payload& payload) {
  // Each cluster's mean hypothesis: the centroid moved by the mean range along the mean bearing.
  MessageGeometry g;
  double total = 0.0;
  for (const auto& c : payload.clusters) {
    const double a = c.centroid.z() + c.mean.y();
    g.points.push_back(c.centroid.head<2>().cast<double>() + c.mean.x() * Eigen::Vector2d(std::cos(a), std::sin(a)));
    g.weights.push_back(c.weight);
    total += g.weights.back();
  }
  for (double& w : g.weights) w /= total;
  return g;
}

void Prorok::encode(const Payload& payload, ByteWriter& w) {
  for (const auto& c : payload.clusters) {
    w.f32(c.centroid.x()), w.f32(c.centroid.y()), w.f32(c.centroid.z()), w.f32(c.weight);
    w.f32(c.mean.x()), w.f32(c.mean.y()), w.f32(c.variance.x()), w.f32(c.variance.y());
  }
}

ProrokPayload Prorok::decode(ByteReader& r, std::size_t count) {
  ProrokPayload p;
  p.clusters.resize(count);
  for (auto& c : p.clusters) {
    c.centroid.x() = r.f32(), c.centroid.y() = r.f32(), c.centroid.z() = r.f32(), c.weight = r.f32();
    c.mean.x() = r.f32(), c.mean.y() = r.f32(), c.variance.x() = r.f32(), c.variance.y() = r.f32();
    require_valid(c.weight >= 0.0f && c.variance.x() > 0.0f && c.variance.y() > 0.0f, "invalid Prorok cluster");
  }
  return p;
}

}  // namespace cmcl::localization
