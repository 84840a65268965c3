#include "cmcl/localization/exchange/kmeans.hpp"
#include "cmcl/core/pose.hpp"
#include "cmcl/localization/vector_clones.hpp"
#include "../vector_lanes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

namespace cmcl::localization {
namespace {

/// The points as runs of bitwise-equal neighbours: a resampled set holds each survivor's copies
/// side by side, so its 10000 hypotheses are a few thousand runs. Every step below treats a run's
/// points one by one in their order where the order matters (sums), and once where it does not.
struct PointRuns {
  std::vector<double> x, y;
  std::vector<std::uint32_t> length;
  std::size_t points = 0;

  std::size_t size() const { return length.size(); }
  Eigen::Vector2d at(std::size_t r) const { return {x[r], y[r]}; }
};

/// The runs of `source`, in buffers kept by the thread (their pages stay mapped between messages).
const PointRuns& runs_of(std::span<const Eigen::Vector2d> source) {
  // Looked up once: in a shared library every use of a thread_local is a call.
  thread_local PointRuns runs_kept;
  PointRuns& runs = runs_kept;
  runs.x.clear(), runs.y.clear(), runs.length.clear();
  runs.points = source.size();
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d& p = source[i];
    if (i > 0 && same_bits(p, source[i - 1]) && runs.length.back() < std::numeric_limits<std::uint32_t>::max()) {
      ++runs.length.back();
    } else {
      runs.x.push_back(p.x()), runs.y.push_back(p.y()), runs.length.push_back(1);
    }
  }
  return runs;
}

using lanes::Doubles;
using lanes::Int64s;
using lanes::kLanes;
using lanes::load;
using lanes::Uint32s;

/// Runs per block of the seeding's sums.
constexpr std::size_t kSumBlock = 256;

/// One seeding step over the runs: d2[r] = min(d2[r], |p_r - c|^2), the expression of a point by
/// point loop, and block_sum[b] = the points' d2 summed over runs [b kSumBlock, (b + 1) kSumBlock)
/// in eight lanes (an order of its own).
CMCL_VECTOR_CLONES void nearer_distances(const double* __restrict px, const double* __restrict py, const std::uint32_t* __restrict length,
                                         std::size_t runs, double x, double y, double* __restrict d2, double* __restrict block_sum) {
  for (std::size_t b0 = 0; b0 < runs; b0 += kSumBlock) {
    const std::size_t end = std::min(runs, b0 + kSumBlock);
    Doubles lanes = {};
    std::size_t i = b0;
    for (; i + kLanes <= end; i += kLanes) {
      Doubles vx, vy, near;
      Uint32s copies;
      load(vx, px + i), load(vy, py + i), load(near, d2 + i);
      std::memcpy(&copies, length + i, sizeof copies);
      const Doubles count = __builtin_convertvector(copies, Doubles);
      const Doubles dx = vx - x, dy = vy - y, d = dx * dx + dy * dy;
      near = d < near ? d : near;
      std::memcpy(d2 + i, &near, sizeof near);
      lanes += count * near;
    }
    double sum = 0.0;
    for (; i < end; ++i) {
      const double dx = px[i] - x, dy = py[i] - y;
      d2[i] = std::min(d2[i], dx * dx + dy * dy);
      sum += static_cast<double>(length[i]) * d2[i];
    }
    for (std::size_t l = 0; l < kLanes; ++l) sum += lanes[l];
    block_sum[b0 / kSumBlock] = sum;
  }
}

/// The k-means++ draw as the plain algorithm makes it, point by point: the total of d2 summed in
/// order, u = r total, and the first point whose d2 exceeds what is left of u.
std::size_t sequential_pick(const PointRuns& runs, const std::vector<double>& d2, double r) {
  double total = 0.0;
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (std::uint32_t l = 0; l < runs.length[k]; ++l) total += d2[k];
  double u = r * total;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (std::uint32_t l = 0; l < runs.length[k]; ++l) {
      if (u < d2[k]) return k;
      u -= d2[k];
    }
  }
  return runs.size() - 1;
}

/// The same draw from the block sums, without the two sequential chains. Every partial sum here
/// and in the plain algorithm is a sum of n non-negative terms, so each is within (n - 1) 2^-53
/// times the total of the exact one (Higham, "Accuracy and Stability of Numerical Algorithms",
/// 4.2), and so are u and what is left of it. Where the run found is further than 16 (n + 1) 2^-53
/// total (four times those errors together) from both its neighbouring thresholds, the plain
/// algorithm picks the same run; otherwise it is asked.
std::size_t pick_by_distance(const PointRuns& runs, const std::vector<double>& d2, const std::vector<double>& block_sum, double total,
                             double r, double margin_scale) {
  const double u = r * total;
  const double margin = margin_scale * static_cast<double>(runs.points + 1) * 0x1.0p-49 * total;
  if (!std::isfinite(total) || !(margin < total)) return sequential_pick(runs, d2, r);
  double before = 0.0;
  std::size_t block = 0;
  for (; block < block_sum.size() && !(before + block_sum[block] > u); ++block) before += block_sum[block];
  if (block == block_sum.size()) return u - before > margin ? runs.size() - 1 : sequential_pick(runs, d2, r);
  const std::size_t end = std::min(runs.size(), (block + 1) * kSumBlock);
  for (std::size_t k = block * kSumBlock; k < end; ++k) {
    const double through = before + static_cast<double>(runs.length[k]) * d2[k];
    if (through > u) return u - before > margin && through - u > margin ? k : sequential_pick(runs, d2, r);
    before = through;
  }
  return sequential_pick(runs, d2, r);
}

std::vector<Eigen::Vector2d> seed_centres(const PointRuns& runs, int k, Rng& rng, double margin_scale) {
  const std::size_t n = runs.size();
  if (n == 0 || k < 1) return {};
  std::size_t first = rng.uniform_index(runs.points);
  std::size_t run = 0;
  while (first >= runs.length[run]) first -= runs.length[run++];
  std::vector<Eigen::Vector2d> centres{runs.at(run)};
  thread_local std::vector<double> d2_kept, block_sum_kept;
  std::vector<double>& d2 = d2_kept;
  std::vector<double>& block_sum = block_sum_kept;
  d2.assign(n, std::numeric_limits<double>::infinity());
  block_sum.resize((n + kSumBlock - 1) / kSumBlock);
  while (static_cast<int>(centres.size()) < k) {
    nearer_distances(runs.x.data(), runs.y.data(), runs.length.data(), n, centres.back().x(), centres.back().y(), d2.data(),
                     block_sum.data());
    double total = 0.0;
    for (double s : block_sum) total += s;
    // The plain sum is positive, infinite or NaN exactly when this one is.
    if (!(total > 0.0)) break;
    centres.push_back(runs.at(pick_by_distance(runs, d2, block_sum, total, rng.uniform01(), margin_scale)));
  }
  return centres;
}

/// Lloyd's assignment step: label[i] is the first centre of least squared distance to point i.
/// Sixteen points at a time go through all centres with their coordinates, best distances and
/// labels in vector registers; the expression and the order of the centres are those of a point
/// by point search, so the labels are the same.
CMCL_VECTOR_CLONES void assign_nearest(const double* __restrict px, const double* __restrict py, std::size_t n, const double* __restrict cx,
                                       const double* __restrict cy, std::size_t kc, std::uint32_t* __restrict label) {
  std::size_t i0 = 0;
  for (; i0 + 2 * kLanes <= n; i0 += 2 * kLanes) {
    Doubles x0, x1, y0, y1;
    load(x0, px + i0), load(x1, px + i0 + kLanes), load(y0, py + i0), load(y1, py + i0 + kLanes);
    Doubles best0 = Doubles{} + std::numeric_limits<double>::infinity(), best1 = best0;
    Int64s nearest0 = {}, nearest1 = {};
    for (std::size_t c = 0; c < kc; ++c) {
      const Doubles dx0 = x0 - cx[c], dy0 = y0 - cy[c], dx1 = x1 - cx[c], dy1 = y1 - cy[c];
      const Doubles d0 = dx0 * dx0 + dy0 * dy0, d1 = dx1 * dx1 + dy1 * dy1;
      const Int64s nearer0 = d0 < best0, nearer1 = d1 < best1, index = Int64s{} + static_cast<std::int64_t>(c);
      nearest0 = nearer0 ? index : nearest0, nearest1 = nearer1 ? index : nearest1;
      best0 = nearer0 ? d0 : best0, best1 = nearer1 ? d1 : best1;
    }
    for (std::size_t j = 0; j < kLanes; ++j) {
      label[i0 + j] = static_cast<std::uint32_t>(nearest0[j]), label[i0 + kLanes + j] = static_cast<std::uint32_t>(nearest1[j]);
    }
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

std::vector<Eigen::Vector2d> kmeans_plus_plus(std::span<const Eigen::Vector2d> points, int k, Rng& rng, double margin_scale) {
  return seed_centres(runs_of(points), k, rng, margin_scale);
}

GaussianMixturePayload kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, Rng& rng) {
  GaussianMixturePayload out;
  if (points.empty() || k < 1) return out;
  const PointRuns& runs = runs_of(points);
  std::vector<Eigen::Vector2d> centres = seed_centres(runs, k, rng, 1.0);
  // Lloyd iterations; an empty cluster keeps its centre (and is dropped at the end if still empty).
  // The clusters' sums add their points one by one in the points' order.
  const std::size_t kc = centres.size(), nr = runs.size();
  std::vector<double> cx(kc), cy(kc);
  thread_local std::vector<std::uint32_t> label_kept;
  std::vector<std::uint32_t>& label = label_kept;
  label.resize(nr);
  std::vector<Eigen::Vector2d> sum(kc);
  std::vector<std::size_t> count(kc);
  const auto assign_and_sum = [&] {
    for (std::size_t c = 0; c < kc; ++c) cx[c] = centres[c].x(), cy[c] = centres[c].y();
    assign_nearest(runs.x.data(), runs.y.data(), nr, cx.data(), cy.data(), kc, label.data());
    std::fill(sum.begin(), sum.end(), Eigen::Vector2d::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t r = 0; r < nr; ++r) {
      const Eigen::Vector2d p = runs.at(r);
      Eigen::Vector2d s = sum[label[r]];
      for (std::uint32_t l = 0; l < runs.length[r]; ++l) s += p;
      sum[label[r]] = s, count[label[r]] += runs.length[r];
    }
    for (std::size_t c = 0; c < kc; ++c) {
      if (count[c]) centres[c] = sum[c] / static_cast<double>(count[c]);
    }
  };
  for (int it = 0; it < iterations; ++it) assign_and_sum();
  assign_and_sum();  // the final labels; their means are the clusters'
  std::vector<Eigen::Matrix2d> covs(kc, Eigen::Matrix2d::Zero());
  for (std::size_t r = 0; r < nr; ++r) {
    const Eigen::Vector2d d = runs.at(r) - centres[label[r]];
    const Eigen::Matrix2d dd = d * d.transpose();
    Eigen::Matrix2d& cov = covs[label[r]];
    for (std::uint32_t l = 0; l < runs.length[r]; ++l) cov += dd;
  }
  for (std::size_t c = 0; c < kc; ++c) {
    if (count[c] == 0) continue;
    const Eigen::Matrix2d cov = covs[c] / static_cast<double>(count[c]);
    out.clusters.push_back({centres[c].cast<float>(),
                            Eigen::Vector3f(static_cast<float>(cov(0, 0)), static_cast<float>(cov(0, 1)), static_cast<float>(cov(1, 1))),
                            static_cast<float>(static_cast<double>(count[c]) / static_cast<double>(runs.points))});
  }
  return out;
}

GaussianMixturePayload KMeans::compress(const CompressInput& input, const Config& config, Rng& rng) {
  if (config.original) return original_kmeans_clusters(input.hypotheses, config.k, config.iterations, input.range_m, rng);
  return kmeans_clusters(input.hypotheses, config.k, config.iterations, rng);
}

GaussianMixturePayload original_kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, double range_m, Rng& rng) {
  GaussianMixturePayload out;
  if (points.empty() || k < 1) return out;
  const std::size_t kc = static_cast<std::size_t>(k);
  std::vector<Eigen::Vector2d> centres(kc);
  for (auto& c : centres) c = points[rng.uniform_index(points.size())];
  std::vector<bool> empty(kc, false);  // a centre of 0/0: no point is ever nearer to it
  std::vector<std::size_t> label(points.size());
  std::vector<std::size_t> count(kc);
  const auto assign_and_average = [&] {
    for (std::size_t i = 0; i < points.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < kc; ++c) {
        const double d = (points[i] - centres[c]).squaredNorm();
        if (!empty[c] && d < best) best = d, label[i] = c;
      }
    }
    std::vector<Eigen::Vector2d> sum(kc, Eigen::Vector2d::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t i = 0; i < points.size(); ++i) sum[label[i]] += points[i], ++count[label[i]];
    for (std::size_t c = 0; c < kc; ++c) {
      if (count[c] == 0) empty[c] = true;
      if (!empty[c]) centres[c] = sum[c] / static_cast<double>(count[c]);
    }
  };
  for (int it = 0; it < iterations; ++it) assign_and_average();
  assign_and_average();
  std::vector<Eigen::Vector2d> var(kc, Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < points.size(); ++i) var[label[i]] += (points[i] - centres[label[i]]).cwiseAbs2();
  for (std::size_t c = 0; c < kc; ++c) {
    if (empty[c]) {
      out.clusters.push_back({Eigen::Vector2f::Zero(), Eigen::Vector3f::Zero(), 0.0f});
      continue;
    }
    const Eigen::Vector2d v = var[c] / static_cast<double>(count[c]);
    out.clusters.push_back(
        {centres[c].cast<float>(),
         Eigen::Vector3f(static_cast<float>(v.x() + 0.0995 * range_m), 0.0f, static_cast<float>(v.y() + 0.00998 * range_m)),
         static_cast<float>(static_cast<double>(count[c]) / static_cast<double>(points.size()))});
  }
  return out;
}

std::optional<std::vector<double>> original_kmeans_likelihood(const GaussianMixturePayload& payload, const ParticleSet& receiver) {
  for (const auto& c : payload.clusters) {
    if (c.weight == 0.0f) return std::nullopt;
  }
  std::vector<double> factor(receiver.size(), 0.0);
  for (const auto& c : payload.clusters) {
    const double sxx = c.covariance_m2.x(), syy = c.covariance_m2.z();
    for (std::size_t i = 0; i < receiver.size(); ++i) {
      const double dx = receiver.x[i] - c.mean_m.x(), dy = receiver.y[i] - c.mean_m.y();
      factor[i] += c.weight * std::exp(-0.5 * (dx * dx / sxx + dy * dy / syy));
    }
  }
  return factor;
}

namespace {
Eigen::Matrix2d noisy_covariance(const GaussianCluster& c, double noise_variance_m2) {
  Eigen::Matrix2d s;
  s << c.covariance_m2.x() + noise_variance_m2, c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z() + noise_variance_m2;
  return s;
}

/// q_i = d_i' A d_i with d_i = (x_i - mx, y_i - my) and A = [a b; c e] for every receiver particle,
/// as Eigen evaluates d.dot(A * d) for one particle (the products, then their sums), and a byte
/// per particle, 1 where q_i <= kGaussianCutoff. An element-wise loop, so that it vectorises.
CMCL_VECTOR_CLONES void quadratic_forms(const double* __restrict x, const double* __restrict y, std::size_t n, double mx, double my,
                                        double a, double b, double c, double e, double* __restrict q, std::uint8_t* __restrict near) {
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    q[i] = dx * (a * dx + b * dy) + dy * (c * dx + e * dy);
    near[i] = q[i] <= kGaussianCutoff;
  }
}
}  // namespace

std::vector<double> GaussianMixtureMethod::likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2) {
  // Component by component, the quadratic forms of all particles in vector registers, then the
  // exp of those within the cutoff: each particle's sum adds the components in their order.
  const std::size_t n = receiver.size();
  std::vector<double> factor(n, 0.0);
  thread_local std::vector<double> form_kept;
  thread_local std::vector<std::uint8_t> near_kept;
  std::vector<double>& form = form_kept;
  std::vector<std::uint8_t>& near = near_kept;
  form.resize(n), near.resize(n);
  for (const auto& c : payload.clusters) {
    const Eigen::Matrix2d s = noisy_covariance(c, noise_variance_m2);
    const Eigen::Matrix2d inv = s.inverse();
    const double norm = c.weight / (2.0 * std::numbers::pi * std::sqrt(s.determinant()));
    quadratic_forms(receiver.x.data(), receiver.y.data(), n, c.mean_m.x(), c.mean_m.y(), inv(0, 0), inv(0, 1), inv(1, 0), inv(1, 1),
                    form.data(), near.data());
    lanes::for_each_set(near, [&](std::size_t i) { factor[i] += norm * std::exp(-0.5 * form[i]); });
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
    require_valid(valid_component(c), "invalid Gaussian component");
  }
  return p;
}

}  // namespace cmcl::localization
