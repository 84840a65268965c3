#include "cmcl/localization/exchange/kmeans.hpp"
#include "cmcl/localization/vector_clones.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace cmcl::localization {
namespace {

/// Lloyd's assignment step: label[i] is the first centre of least squared distance to point i.
/// Blocks of points go through all centres with their best distances in registers, so the
/// block's loop vectorises; the expression and the order of the centres are those of a point by
/// point search, so the labels are the same.
CMCL_VECTOR_CLONES void assign_nearest(const double* __restrict px, const double* __restrict py, std::size_t n, const double* __restrict cx,
                                       const double* __restrict cy, std::size_t kc, std::uint32_t* __restrict label) {
  constexpr std::size_t kBlock = 64;
  std::size_t i0 = 0;
  for (; i0 + kBlock <= n; i0 += kBlock) {
    double best[kBlock];
    std::uint32_t nearest[kBlock];
    for (std::size_t j = 0; j < kBlock; ++j) best[j] = std::numeric_limits<double>::infinity(), nearest[j] = 0;
    for (std::size_t c = 0; c < kc; ++c) {
      const double x = cx[c], y = cy[c];
      const auto index = static_cast<std::uint32_t>(c);
      for (std::size_t j = 0; j < kBlock; ++j) {
        const double dx = px[i0 + j] - x, dy = py[i0 + j] - y;
        const double d = dx * dx + dy * dy;
        nearest[j] = d < best[j] ? index : nearest[j];
        best[j] = std::min(best[j], d);  // d where d < best[j]
      }
    }
    for (std::size_t j = 0; j < kBlock; ++j) label[i0 + j] = nearest[j];
  }
  for (std::size_t i = i0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < kc; ++c) {
      const double dx = px[i] - cx[c], dy = py[i] - cy[c];
      const double d = dx * dx + dy * dy;
      if (d < best) best = d, label[i] = static_cast<std::uint32_t>(c);
    }
  }
}

}  // namespace

std::vector<Eigen::Vector2d> kmeans_plus_plus(std::span<const Eigen::Vector2d> points, int k, Rng& rng) {
  const std::size_t n = points.size();
  if (n == 0 || k < 1) return {};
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
  return centres;
}

GaussianMixturePayload kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, Rng& rng) {
  GaussianMixturePayload out;
  const std::size_t n = points.size();
  if (n == 0 || k < 1) return out;
  std::vector<Eigen::Vector2d> centres = kmeans_plus_plus(points, k, rng);
  // Lloyd iterations; an empty cluster keeps its centre (and is dropped at the end if still empty).
  const std::size_t kc = centres.size();
  std::vector<double> px(n), py(n), cx(kc), cy(kc);
  for (std::size_t i = 0; i < n; ++i) px[i] = points[i].x(), py[i] = points[i].y();
  std::vector<std::uint32_t> label(n, 0);
  const auto assign = [&] {
    for (std::size_t c = 0; c < kc; ++c) cx[c] = centres[c].x(), cy[c] = centres[c].y();
    assign_nearest(px.data(), py.data(), n, cx.data(), cy.data(), kc, label.data());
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
    out.clusters.push_back({mean.cast<float>(),
                            Eigen::Vector3f(static_cast<float>(cov(0, 0)), static_cast<float>(cov(0, 1)), static_cast<float>(cov(1, 1))),
                            static_cast<float>(static_cast<double>(count) / static_cast<double>(n))});
  }
  return out;
}

GaussianMixturePayload KMeans::compress(const CompressInput& input, const Config& config, Rng& rng) {
  return kmeans_clusters(input.hypotheses, config.k, config.iterations, rng);
}

namespace {
Eigen::Matrix2d noisy_covariance(const GaussianCluster& c, double noise_variance_m2) {
  Eigen::Matrix2d s;
  s << c.covariance_m2.x() + noise_variance_m2, c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z() + noise_variance_m2;
  return s;
}
}  // namespace

std::vector<double> GaussianMixtureMethod::likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2) {
  std::vector<double> factor(receiver.size(), 0.0);
  for (const auto& c : payload.clusters) {
    const Eigen::Matrix2d s = noisy_covariance(c, noise_variance_m2);
    const Eigen::Matrix2d inv = s.inverse();
    const double norm = c.weight / (2.0 * std::numbers::pi * std::sqrt(s.determinant()));
    for (std::size_t i = 0; i < receiver.size(); ++i) {
      const Eigen::Vector2d d(receiver.x[i] - c.mean_m.x(), receiver.y[i] - c.mean_m.y());
      const double q = d.dot(inv * d);
      if (q <= kGaussianCutoff) factor[i] += norm * std::exp(-0.5 * q);
    }
  }
  return factor;
}

std::optional<Eigen::Vector2d> GaussianMixtureMethod::sample_proposal(const Payload& payload, double noise_variance_m2, Rng& rng) {
  if (payload.clusters.empty()) return std::nullopt;
  const auto& clusters = payload.clusters;
  const auto& c = clusters[pick_by_weight(
      clusters.size(), [&](std::size_t i) { return double(clusters[i].weight); }, rng)];
  // The variance is rounded through its square root, as the recorded results were computed.
  const double sigma = std::sqrt(noise_variance_m2);
  const Eigen::Matrix2d l = noisy_covariance(c, sigma * sigma).llt().matrixL();
  const double nx = rng.normal(), ny = rng.normal();
  return c.mean_m.cast<double>() + l * Eigen::Vector2d(nx, ny);
}

MessageGeometry GaussianMixtureMethod::geometry(const Payload& payload) {
  MessageGeometry g;
  double total = 0.0;
  for (const auto& c : payload.clusters) {
    g.points.push_back(c.mean_m.cast<double>());
    g.weights.push_back(c.weight);
    total += g.weights.back();
    Eigen::Matrix2d cov;
    cov << c.covariance_m2.x(), c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z();
    g.gaussians.push_back({c.mean_m.cast<double>(), cov});
  }
  for (double& w : g.weights) w /= total;
  return g;
}

void GaussianMixtureMethod::encode(const Payload& payload, ByteWriter& w) {
  for (const auto& c : payload.clusters) {
    w.f32(c.mean_m.x()), w.f32(c.mean_m.y());
    w.f32(c.covariance_m2.x()), w.f32(c.covariance_m2.y()), w.f32(c.covariance_m2.z()), w.f32(c.weight);
  }
}

GaussianMixturePayload GaussianMixtureMethod::decode(ByteReader& r, std::size_t count) {
  GaussianMixturePayload p;
  p.clusters.resize(count);
  for (auto& c : p.clusters) {
    c.mean_m.x() = r.f32(), c.mean_m.y() = r.f32();
    c.covariance_m2.x() = r.f32(), c.covariance_m2.y() = r.f32(), c.covariance_m2.z() = r.f32(), c.weight = r.f32();
    const auto& v = c.covariance_m2;
    require_valid(c.weight >= 0.0f && v.x() >= 0.0f && v.z() >= 0.0f && v.x() * v.z() - v.y() * v.y() >= -1e-6f * (v.x() * v.z() + 1e-12f),
                  "invalid Gaussian component");
  }
  return p;
}

}  // namespace cmcl::localization
