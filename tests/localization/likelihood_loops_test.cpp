// The fused likelihoods of Prorok, the Gaussian mixtures and the point methods leave out, before
// any square root, atan2 or exp, the particles a component certainly skips or gives exactly 0, and
// compute the rest in vector registers (docs/benchmarks.md, "Fusion at the floor of its exact
// sums"). Each must equal, bit for bit, the plain particle by particle loop written here from
// docs/exchange-methods.md, on beliefs near and far, narrow and wide bearing windows and
// components that cannot be culled.

#include "cmcl/core/pose.hpp"
#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/fast_exp.hpp"
#include "cmcl/localization/kernel_thinning.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace cmcl::localization {
namespace {

/// Receivers over a 40 m square, a few far away, on a centroid and on each other.
ParticleSet receiver(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  ParticleSet p(n);
  for (std::size_t i = 0; i < n; ++i) p.set(i, {rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0), rng.uniform(-3.0, 3.0)});
  for (std::size_t i = 0; i + 7 < n; i += 97) p.set(i, {1e3 * rng.normal(), 1e3 * rng.normal(), 0.0});
  for (std::size_t i = 5; i + 1 < n; i += 131) p.set(i + 1, {p.x[i], p.y[i], p.theta[i]});
  return p;
}

/// A belief resampled with copies side by side, spread `spread_m` around (2, 1).
ParticleSet observer(std::size_t n, double spread_m, std::uint64_t seed) {
  Rng rng(seed);
  ParticleSet p(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.set(i, {2.0 + spread_m * rng.normal(), 1.0 + spread_m * rng.normal(), 0.4 + spread_m * rng.normal()});
    p.weight[i] = rng.uniform01();
  }
  return p;
}

void expect_same_bits(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  std::size_t differing = 0, nonzero = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    differing += std::bit_cast<std::uint64_t>(got[i]) != std::bit_cast<std::uint64_t>(want[i]);
    nonzero += want[i] != 0.0;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(nonzero, 0u) << "the case tests nothing";
}

std::vector<double> prorok_loop(const ProrokPayload& payload, const ParticleSet& r) {
  std::vector<double> factor(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    double f = 0.0;
    for (const auto& c : payload.clusters) {
      const double vr = c.variance.x(), vb = c.variance.y();
      const double dx = r.x[i] - c.centroid.x(), dy = r.y[i] - c.centroid.y();
      const double dr = std::sqrt(dx * dx + dy * dy) - c.mean.x();
      if (dr * dr / vr > kGaussianCutoff) continue;
      const double db = wrap_angle(std::atan2(dy, dx) - c.centroid.z() - c.mean.y());
      f += c.weight * std::exp(-0.5 * (dr * dr / vr + db * db / vb)) / (2.0 * std::numbers::pi * std::sqrt(vr * vb));
    }
    factor[i] = f;
  }
  return factor;
}

std::vector<double> mixture_loop(const GaussianMixturePayload& payload, const ParticleSet& r, double noise_m2) {
  std::vector<double> factor(r.size(), 0.0);
  for (const auto& c : payload.clusters) {
    Eigen::Matrix2d s;
    s << c.covariance_m2.x() + noise_m2, c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z() + noise_m2;
    const Eigen::Matrix2d inv = s.inverse();
    const double norm = c.weight / (2.0 * std::numbers::pi * std::sqrt(s.determinant()));
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Eigen::Vector2d d(r.x[i] - c.mean_m.x(), r.y[i] - c.mean_m.y());
      const double q = d.dot(inv * d);
      if (q <= kGaussianCutoff) factor[i] += norm * std::exp(-0.5 * q);
    }
  }
  return factor;
}

/// The kernel mean of every particle over the points: exp_core of each exponent clamped at
/// kMinExponent (0 there), summed in eight interleaved lanes, divided by the count, times the norm.
std::vector<double> points_loop(const PointPayload& payload, const ParticleSet& r, double noise_m2) {
  std::vector<double> factor(r.size());
  const double neg_inv = -1.0 / (2.0 * noise_m2);
  const std::size_t n = payload.points.size();
  for (std::size_t i = 0; i < r.size(); ++i) {
    std::vector<double> row(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = double(payload.points[j].x()) - r.x[i], dy = double(payload.points[j].y()) - r.y[i];
      const double e = (dx * dx + dy * dy) * neg_inv;
      row[j] = e <= fast_exp::kMinExponent ? 0.0 : fast_exp::exp_core(e);
    }
    double lanes[8] = {};
    std::size_t j = 0;
    for (; j + 8 <= n; j += 8)
      for (std::size_t l = 0; l < 8; ++l) lanes[l] += row[j + l];
    double total = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
    for (; j < n; ++j) total += row[j];
    factor[i] = total / static_cast<double>(n) * (1.0 / (2.0 * std::numbers::pi * noise_m2));
  }
  return factor;
}

ExchangeMessage message_of(MethodId method, const ParticleSet& observer, int size, std::uint64_t seed) {
  ExchangeConfig config;
  if (!method.info()->size_meaning.empty()) config.set_size(size);
  Rng rng(seed);
  return compress_belief(method, observer, 3.0, 0.2, 0, 1, 0.0, config, rng);
}

TEST(LikelihoodLoops, ProrokEqualsThePlainLoop) {
  const ParticleSet r = receiver(4099, 1);
  for (const double spread : {0.05, 0.3, 2.0}) {
    for (const int k : {1, 8, 64}) {
      const auto m = message_of(MethodId::of<Prorok>(), observer(2000, spread, 2), k, 3);
      const auto& payload = std::get<MethodPayload<Prorok>>(m.payload).value;
      expect_same_bits(Prorok::likelihood(payload, r, 0.0), prorok_loop(payload, r));
    }
  }
}

TEST(LikelihoodLoops, ProrokEqualsThePlainLoopForEveryBearingWindow) {
  // Bearing variances from a window of a few milliradians to one wider than pi / 2 and one that
  // covers the circle; ranges of 0, below the reach and negative.
  const ParticleSet r = receiver(1031, 4);
  for (const float vb : {1e-8f, 1e-4f, 9e-4f, 2e-3f, 4e-3f, 1e-2f, 1.0f}) {
    for (const float m : {0.0f, 0.05f, 3.0f, -1.0f}) {
      ProrokPayload payload;
      payload.clusters.push_back({Eigen::Vector3f(1.0f, -2.0f, 2.9f), 0.7f, Eigen::Vector2f(m, 3.1f), Eigen::Vector2f(0.2f, vb)});
      payload.clusters.push_back({Eigen::Vector3f(-4.0f, 3.0f, -0.3f), 0.3f, Eigen::Vector2f(m + 5.0f, -0.2f), Eigen::Vector2f(1e-3f, vb)});
      // And particles about each cluster's mean hypothesis, from 1e-5 rad to 3 rad off its bearing.
      ParticleSet near = r;
      for (const auto& c : payload.clusters) {
        for (const double off : {1e-5, 1e-4, 1e-3, 1e-2, 3e-2, 0.1, 0.5, 1.0, 1.5, 2.0, 3.0}) {
          for (const double sign : {-1.0, 1.0}) {
            const double a = double(c.centroid.z()) + double(c.mean.y()) + sign * off, rho = std::abs(double(c.mean.x())) + 0.01;
            near.x.push_back(c.centroid.x() + rho * std::cos(a)), near.y.push_back(c.centroid.y() + rho * std::sin(a));
            near.theta.push_back(0.0), near.weight.push_back(1.0);
          }
        }
      }
      expect_same_bits(Prorok::likelihood(payload, near, 0.0), prorok_loop(payload, near));
    }
  }
}

TEST(LikelihoodLoops, MixturesEqualThePlainLoop) {
  const ParticleSet r = receiver(4099, 5);
  for (const MethodId method : {MethodId::of<KMeans>(), MethodId::of<Gmm>()}) {
    for (const double spread : {0.05, 0.3, 2.0}) {
      for (const int k : {1, 8, 64}) {
        const auto m = message_of(method, observer(2000, spread, 6), k, 7);
        const auto& payload = std::visit(
            []<class M>(const MethodPayload<M>& p) -> const GaussianMixturePayload& {
              if constexpr (std::is_same_v<typename M::Payload, GaussianMixturePayload>) return p.value;
              throw std::logic_error("not a mixture");
            },
            m.payload);
        for (const double noise : {1e-4, 0.045, 4.0}) {
          expect_same_bits(GaussianMixtureMethod::likelihood(payload, r, noise), mixture_loop(payload, r, noise));
        }
      }
    }
  }
}

TEST(LikelihoodLoops, PointMethodsEqualThePlainLoop) {
  const ParticleSet r = receiver(1031, 8);
  for (const double spread : {0.05, 2.0}) {
    const auto m = message_of(MethodId::of<Naive>(), observer(777, spread, 9), 0, 10);
    const auto& payload = std::get<MethodPayload<Naive>>(m.payload).value;
    // From a variance whose exponents reach kMinExponent within a metre to one where no row
    // clamps.
    for (const double noise : {1e-3, 0.045, 1e3}) {
      expect_same_bits(Naive::likelihood(payload, r, noise), points_loop(payload, r, noise));
    }
  }
  // A NaN point makes every row NaN, as the plain loop does: no row is skipped by the box.
  const auto m = message_of(MethodId::of<Naive>(), observer(64, 0.05, 11), 0, 12);
  PointPayload broken = std::get<MethodPayload<Naive>>(m.payload).value;
  broken.points[5].x() = std::numeric_limits<float>::quiet_NaN();
  expect_same_bits(Naive::likelihood(broken, r, 1e-3), points_loop(broken, r, 1e-3));
}

}  // namespace
}  // namespace cmcl::localization
