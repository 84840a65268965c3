#include "cmcl/localization/exchange/prorok.hpp"

#include "cmcl/core/pose.hpp"
#include "cmcl/localization/vector_clones.hpp"
#include "../vector_lanes.hpp"

#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>

namespace cmcl::localization {

Eigen::Vector2d polar_from(const Eigen::Vector3f& centroid, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - centroid.head<2>().cast<double>();
  return {d.norm(), wrap_angle(std::atan2(d.y(), d.x()) - static_cast<double>(centroid.z()))};
}

ProrokPayload prorok_clusters(const ParticleSet& observer, std::span<const Eigen::Vector2d> hypotheses, int k, double range_var_m2,
                              double bearing_var_rad2, bool wrap_deviations) {
  // Every cluster is a range of one index order, its indices ascending; a split partitions its
  // range stably. The buffers are kept by the thread (fresh ones cost more in page faults).
  struct Cluster {
    std::size_t begin, end;
  };
  // Looked up once: in a shared library every use of a thread_local is a call.
  thread_local std::vector<std::uint32_t> order_kept, right_kept;
  std::vector<std::uint32_t>& order = order_kept;
  std::vector<std::uint32_t>& right = right_kept;
  order.resize(observer.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  std::vector<Cluster> clusters{{0, order.size()}};

  // Weighted mean and variance of both axes (0: x, 1: y) over a cluster: each sum as a loop over
  // one axis would make it, the two axes side by side.
  using AxisStats = std::array<std::pair<double, double>, 2>;
  const auto cluster_stats = [&](Cluster c) {
    double w = 0, mx = 0, my = 0;
    for (std::size_t j = c.begin; j < c.end; ++j) {
      const std::uint32_t i = order[j];
      w += observer.weight[i], mx += observer.weight[i] * observer.x[i], my += observer.weight[i] * observer.y[i];
    }
    if (!(w > 0.0)) return AxisStats{};
    mx /= w, my /= w;
    double vx = 0, vy = 0;
    for (std::size_t j = c.begin; j < c.end; ++j) {
      const std::uint32_t i = order[j];
      vx += observer.weight[i] * (observer.x[i] - mx) * (observer.x[i] - mx);
      vy += observer.weight[i] * (observer.y[i] - my) * (observer.y[i] - my);
    }
    return AxisStats{std::pair{mx, vx / w}, std::pair{my, vy / w}};
  };

  // Split the cluster of largest single-axis variance at its weighted mean, K - 1 times. A
  // cluster's statistics are kept until it is split: only the two new halves are computed.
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
    const auto& v = best_axis == 0 ? observer.x : observer.y;
    const Cluster parent = clusters[best];
    std::size_t left_end = parent.begin;
    right.clear();
    for (std::size_t j = parent.begin; j < parent.end; ++j) {
      if (v[order[j]] < best_mean) {
        order[left_end++] = order[j];
      } else {
        right.push_back(order[j]);
      }
    }
    std::copy(right.begin(), right.end(), order.begin() + static_cast<std::ptrdiff_t>(left_end));
    if (left_end == parent.begin || left_end == parent.end) break;
    const Cluster left{parent.begin, left_end}, upper{left_end, parent.end};
    const auto at = static_cast<std::ptrdiff_t>(best) + 1;
    stats[best] = cluster_stats(left);
    stats.insert(stats.begin() + at, cluster_stats(upper));
    clusters[best] = left;
    clusters.insert(clusters.begin() + at, upper);
  }

  ProrokPayload out;
  double total = 0.0;
  for (double w : observer.weight) total += w;
  // A resampled set holds its copies side by side, and a cluster keeps them in order: the
  // transcendentals of a copy are those of the point before it.
  thread_local std::vector<Eigen::Vector2d> polar_kept;
  std::vector<Eigen::Vector2d>& polar = polar_kept;
  for (const Cluster& cluster : clusters) {
    const std::span<const std::uint32_t> c(order.data() + cluster.begin, cluster.end - cluster.begin);
    double w = 0, x = 0, y = 0, sc = 0, ss = 0;
    RepeatedCosSin heading;
    for (std::size_t i : c) {
      const double wi = observer.weight[i];
      double cos_i, sin_i;
      heading(observer.theta[i], cos_i, sin_i);
      w += wi, x += wi * observer.x[i], y += wi * observer.y[i];
      sc += wi * cos_i, ss += wi * sin_i;
    }
    if (!(w > 0.0)) continue;
    ProrokCluster pc;
    pc.centroid = Eigen::Vector3f(static_cast<float>(x / w), static_cast<float>(y / w), static_cast<float>(std::atan2(ss, sc)));
    pc.weight = static_cast<float>(w / total);
    // (range, bearing) of the cluster's hypotheses seen from its centroid.
    double mr = 0, mbc = 0, mbs = 0;
    polar.clear();
    RepeatedCosSin bearing;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const std::size_t i = c[j];
      const bool copy = j > 0 && same_bits(hypotheses[i], hypotheses[c[j - 1]]);
      polar.push_back(copy ? polar.back() : polar_from(pc.centroid, hypotheses[i]));
      double cos_b, sin_b;
      bearing(polar.back().y(), cos_b, sin_b);
      mr += observer.weight[i] * polar.back().x();
      mbc += observer.weight[i] * cos_b;
      mbs += observer.weight[i] * sin_b;
    }
    mr /= w;
    const double mb = std::atan2(mbs, mbc);
    double vr = 0, vb = 0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double wi = observer.weight[c[j]];
      vr += wi * (polar[j].x() - mr) * (polar[j].x() - mr);
      const double db = wrap_deviations ? wrap_angle(polar[j].y() - mb) : polar[j].y() - mb;
      vb += wi * db * db;
    }
    pc.mean = Eigen::Vector2f(static_cast<float>(mr), static_cast<float>(mb));
    pc.variance = Eigen::Vector2f(static_cast<float>(vr / w + range_var_m2), static_cast<float>(vb / w + bearing_var_rad2));
    out.clusters.push_back(pc);
  }
  return out;
}

ProrokPayload Prorok::compress(const CompressInput& input, const Config& config, Rng&) {
  if (config.original) return prorok_clusters(input.resampled, input.hypotheses, config.k, 0.1 * input.range_m, 0.1, false);
  return prorok_clusters(input.resampled, input.hypotheses, config.k, input.noise.range_variance_m2(input.range_m),
                         input.noise.bearing_variance_rad2());
}

std::vector<double> prorok_original_likelihood(const ProrokPayload& payload, const ParticleSet& receiver) {
  std::vector<double> factor(receiver.size(), 0.0);
  for (std::size_t i = 0; i < receiver.size(); ++i) {
    for (const auto& c : payload.clusters) {
      if (c.weight < 0.01f) continue;
      const Eigen::Vector2d polar = polar_from(c.centroid, {receiver.x[i], receiver.y[i]});
      const double dr = polar.x() - c.mean.x(), db = polar.y() - c.mean.y();
      factor[i] += c.weight * std::exp(-0.5 * (dr * dr / c.variance.x() + db * db / c.variance.y()));
    }
  }
  return factor;
}

namespace {

/// Where a cluster's term is certainly skipped or certainly 0, from squared distances and dot
/// products only (no square root, division or atan2), with margins far above their rounding:
/// - outside the annulus d^2 > outer2 or d^2 < inner2 the range term exceeds the cutoff, so the
///   term is skipped;
/// - beyond the bearing window the bearing term exceeds kZeroExponent and exp() gives exactly 0:
///   with u the window's direction and cos2 = cos^2 of its half width, a particle at d is beyond it
///   where d.u < 0 or (d.u)^2 < cos2 |d|^2 (a half width below pi / 2: `narrow`), or where d.u < 0
///   and (d.u)^2 > cos2 |d|^2 (above pi / 2: `wide`).
struct PolarWindow {
  double cx = 0, cy = 0;
  double outer2 = std::numeric_limits<double>::infinity(), inner2 = -std::numeric_limits<double>::infinity();
  double ux = 0, uy = 0, cos2 = 0;
  bool narrow = false, wide = false;  // the case that applies, if any
};

/// exp(-kZeroExponent / 2) = exp(-800) is below half the smallest subnormal (exp(-745.1)): 0.
constexpr double kZeroExponent = 1600.0;

PolarWindow polar_window(const ProrokCluster& c) {
  PolarWindow w;
  w.cx = c.centroid.x(), w.cy = c.centroid.y();
  const double m = c.mean.x(), vr = c.variance.x(), vb = c.variance.y();
  // |r - m| > reach is a range term above the cutoff; the margins (1e-6 relative, 1e-9 of m)
  // exceed the rounding of r, r - m and the term by seven orders of magnitude.
  const double reach = std::sqrt(kGaussianCutoff * vr) * (1.0 + 1e-6) + 1e-9 * std::abs(m);
  if (m + reach > 0.0) w.outer2 = (m + reach) * (m + reach);
  if (m - reach > 0.0) w.inner2 = (m - reach) * (m - reach);
  // A bearing deviation beyond sqrt(kZeroExponent vb) makes the term exactly 0 (the weight and
  // norm finite); with a margin of 1e-6 rad and 1e-6 relative.
  const double half_width = std::sqrt(kZeroExponent * vb) * (1.0 + 1e-6) + 1e-6;
  if (std::isfinite(c.weight) && std::isfinite(vr * vb) && half_width < std::numbers::pi - 1e-3) {
    const double direction = static_cast<double>(c.centroid.z()) + static_cast<double>(c.mean.y());
    w.ux = std::cos(direction), w.uy = std::sin(direction);
    const double cos_half = std::cos(half_width);
    w.cos2 = cos_half * cos_half;
    (cos_half >= 0.0 ? w.narrow : w.wide) = true;
  }
  return w;
}

/// A byte per receiver particle, 1 where the cluster's term may be neither skipped nor 0
/// (PolarWindow); NaN coordinates stay candidates. An element-wise loop, so that it vectorises.
CMCL_VECTOR_CLONES void polar_candidates(const double* __restrict x, const double* __restrict y, std::size_t n, PolarWindow w,
                                         std::uint8_t* __restrict candidate) {
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - w.cx, dy = y[i] - w.cy;
    const double d2 = dx * dx + dy * dy, along = dx * w.ux + dy * w.uy;
    const double along2 = along * along, edge2 = w.cos2 * d2;
    const bool behind = along < 0.0;
    const bool outside = (d2 > w.outer2) | (d2 < w.inner2);
    const bool beyond = (w.narrow & (behind | (along2 < edge2))) | (w.wide & behind & (along2 > edge2));
    candidate[i] = !(outside | beyond);
  }
}

}  // namespace

std::vector<double> Prorok::likelihood(const Payload& payload, const ParticleSet& receiver, double) {
  // Cluster by cluster, each particle's terms added in the clusters' order. A cluster whose range
  // term alone exceeds the cutoff contributes < exp(-cutoff / 2) of its peak: skipped. The
  // particles a cluster certainly skips or gives exactly 0 are left out before any square root or
  // atan2 (polar_candidates); the others get the term as a particle by particle loop computes it.
  const std::size_t n = receiver.size();
  std::vector<double> factor(n, 0.0);
  thread_local std::vector<std::uint8_t> candidate_kept;
  std::vector<std::uint8_t>& candidate = candidate_kept;
  candidate.resize(n);
  for (const auto& c : payload.clusters) {
    polar_candidates(receiver.x.data(), receiver.y.data(), n, polar_window(c), candidate.data());
    const double vr = c.variance.x(), vb = c.variance.y();
    lanes::for_each_set(candidate, [&](std::size_t i) {
      const double dx = receiver.x[i] - c.centroid.x(), dy = receiver.y[i] - c.centroid.y();
      const double dr = std::sqrt(dx * dx + dy * dy) - c.mean.x();
      if (dr * dr / vr > kGaussianCutoff) return;
      const double db = wrap_angle(std::atan2(dy, dx) - c.centroid.z() - c.mean.y());
      factor[i] += c.weight * std::exp(-0.5 * (dr * dr / vr + db * db / vb)) / (2.0 * std::numbers::pi * std::sqrt(vr * vb));
    });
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

MessageGeometry Prorok::density(const Payload& payload) {
  MessageGeometry g = geometry(payload);
  for (const auto& c : payload.clusters) {
    const double a = c.centroid.z() + c.mean.y();
    const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-u.y(), u.x());
    const double rho = c.mean.x();
    g.gaussians.push_back({c.centroid.head<2>().cast<double>() + rho * u,
                           double(c.variance.x()) * u * u.transpose() + rho * rho * double(c.variance.y()) * v * v.transpose()});
  }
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
