// The fidelity measures against closed forms, Monte Carlo oracles and the thinning law
// 1 - (1 - w)^K (docs/metrics.md, "Fidelity").

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/fidelity.hpp"
#include "cmcl/localization/kernel_thinning.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cmcl::localization {
namespace {

TEST(Fidelity, GaussianDiscProbabilityIsTheRayleighLawWhenCentred) {
  for (const double sigma : {0.05, 0.3, 2.0}) {
    const double r = 0.5;
    const double expected = 1.0 - std::exp(-r * r / (2.0 * sigma * sigma));
    EXPECT_NEAR(gaussian_disc_probability({1, 2}, Eigen::Matrix2d::Identity() * sigma * sigma, {1, 2}, r), expected, 1e-6) << sigma;
  }
}

TEST(Fidelity, GaussianDiscProbabilityMatchesSamplingOffCentreAndAnisotropic) {
  Eigen::Matrix2d cov;
  cov << 0.2, 0.08, 0.08, 0.05;
  const Eigen::Vector2d mean(0.3, -0.2), centre(0.0, 0.0);
  const Eigen::LLT<Eigen::Matrix2d> llt(cov);
  Rng rng(3);
  const int n = 400000;
  int inside = 0;
  for (int i = 0; i < n; ++i) inside += (mean + llt.matrixL() * Eigen::Vector2d(rng.normal(), rng.normal()) - centre).norm() <= 0.5;
  const double p = static_cast<double>(inside) / n;
  EXPECT_NEAR(gaussian_disc_probability(mean, cov, centre, 0.5), p, 4.0 * std::sqrt(p * (1 - p) / n));
  // A degenerate Gaussian is its mean, or a segment.
  EXPECT_EQ(gaussian_disc_probability({0.2, 0}, Eigen::Matrix2d::Zero(), centre, 0.5), 1.0);
  EXPECT_EQ(gaussian_disc_probability({0.6, 0}, Eigen::Matrix2d::Zero(), centre, 0.5), 0.0);
  Eigen::Matrix2d line = Eigen::Matrix2d::Zero();
  line(1, 1) = 0.04;  // along y only, sigma 0.2: P(|y| <= 0.5) at x = 0
  EXPECT_NEAR(gaussian_disc_probability({0, 0}, line, centre, 0.5), std::erf(0.5 / (0.2 * std::numbers::sqrt2)), 1e-9);
}

TEST(Fidelity, BoxMassIsItsAreaShareInTheDisc) {
  MessageGeometry inside;
  inside.boxes = {{{-0.1, -0.1}, {0.1, 0.1}, 25.0}, {{3, 3}, {4, 4}, 0.0}};
  inside.weights = {0.4, 0.6};
  EXPECT_NEAR(density_mass_within(inside, {0, 0}, 0.5), 0.4, 1e-12);
  MessageGeometry around;
  around.boxes = {{{-2, -2}, {2, 2}, 1.0 / 16}};
  around.weights = {1.0};
  EXPECT_NEAR(density_mass_within(around, {0.5, 0.5}, 0.5), std::numbers::pi * 0.25 / 16.0, 1e-4);
}

TEST(Fidelity, MmdOfPointsIsTheKernelOne) {
  Rng rng(5);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < 300; ++i) p.push_back({rng.normal(), 0.5 * rng.normal()});
  MessageGeometry same;
  same.points = p;
  same.weights.assign(p.size(), 1.0 / static_cast<double>(p.size()));
  EXPECT_NEAR(message_mmd(same, p, 1.0, rng), 0.0, 1e-6);
  MessageGeometry few;
  few.points = {p.begin(), p.begin() + 10};
  few.weights.assign(10, 0.1);
  const PointSet2 all = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(p.data()->data(), 300, 2);
  const PointSet2 ten = all.topRows(10);
  EXPECT_NEAR(message_mmd(few, p, 1.0, rng), mmd(ten, {}, all, {}, 1.0), 1e-12);
}

TEST(Fidelity, MmdOfAGaussianAndABoxMatchesTheirSamples) {
  // The closed forms against the same distributions drawn as many points.
  Rng rng(9);
  std::vector<Eigen::Vector2d> sender;
  for (int i = 0; i < 1000; ++i) sender.push_back({0.4 * rng.normal() + 0.5, 0.2 * rng.normal()});
  MessageGeometry gauss;
  Eigen::Matrix2d cov;
  cov << 0.09, 0.02, 0.02, 0.04;
  gauss.points = {{0.3, 0.1}};
  gauss.weights = {1.0};
  gauss.gaussians = {{{0.3, 0.1}, cov}};
  MessageGeometry box;
  box.points = {{0.5, 0.0}};
  box.weights = {1.0};
  box.boxes = {{{0.0, -0.5}, {1.0, 0.5}, 1.0}};
  const Eigen::LLT<Eigen::Matrix2d> llt(cov);
  MessageGeometry gauss_drawn, box_drawn;
  for (int i = 0; i < 4000; ++i) {
    gauss_drawn.points.push_back(Eigen::Vector2d(0.3, 0.1) + llt.matrixL() * Eigen::Vector2d(rng.normal(), rng.normal()));
    box_drawn.points.push_back({rng.uniform01(), rng.uniform01() - 0.5});
  }
  gauss_drawn.weights.assign(4000, 1.0 / 4000);
  box_drawn.weights.assign(4000, 1.0 / 4000);
  EXPECT_NEAR(message_mmd(gauss, sender, 1.0, rng), message_mmd(gauss_drawn, sender, 1.0, rng), 0.01);
  EXPECT_NEAR(message_mmd(box, sender, 1.0, rng), message_mmd(box_drawn, sender, 1.0, rng), 0.01);
}

TEST(Fidelity, MmdAboveTheExactSizeIsAnUnbiasedEstimate) {
  // 3 x kExactMmdElements hypotheses: the drawn estimate's mean over seeds is the exact MMD^2.
  Rng rng(11);
  std::vector<Eigen::Vector2d> sender;
  for (std::size_t i = 0; i < 3 * kExactMmdElements; ++i)
    sender.push_back({0.3 * rng.normal(), 0.3 * rng.normal() + (i % 3 == 0 ? 2.0 : 0.0)});
  MessageGeometry message;
  for (int i = 0; i < 16; ++i) message.points.push_back(sender[static_cast<std::size_t>(i)]);
  message.weights.assign(16, 1.0 / 16);
  const PointSet2 all = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(
      sender.data()->data(), static_cast<Eigen::Index>(sender.size()), 2);
  const PointSet2 q = all.topRows(16);
  const double exact = mmd(q, {}, all, {}, 1.0);
  double mean2 = 0.0;
  const int seeds = 20;
  for (int s = 0; s < seeds; ++s) {
    Rng draws(100 + s);
    const double m = message_mmd(message, sender, 1.0, draws);
    mean2 += m * m / seeds;
  }
  EXPECT_NEAR(std::sqrt(mean2), exact, 0.01 * exact + 1e-3);
}

/// A minority observer: its true mode (0.25 m about the origin) at weight w, three decoys 4 m away.
ParticleSet minority_set(std::size_t n, double w, Rng& rng) {
  ParticleSet p(n);
  const Eigen::Vector2d decoys[3] = {{4, 0}, {0, 4}, {-4, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    const bool truth = static_cast<double>(i) < w * static_cast<double>(n);
    const Eigen::Vector2d c = truth ? Eigen::Vector2d::Zero() : decoys[i % 3];
    p.set(i, {c.x() + 0.08 * rng.normal(), c.y() + 0.08 * rng.normal(), 0.01 * rng.normal()});
  }
  return p;
}

TEST(Fidelity, NaiveKeepsExactlyTheSendersTruthMass) {
  Rng rng(21);
  const ParticleSet a = minority_set(2000, 0.1, rng);
  const ExchangeConfig config;
  for (int k = 0; k < 20; ++k) {
    std::vector<Eigen::Vector2d> hypotheses;
    const auto msg = compress_belief(MethodId::of<Naive>(), a, 1.0, 0.0, 0, 1, 0.0, config, rng, &hypotheses);
    const Eigen::Vector2d truth(1.0 + 0.05 * k, 0.0);
    EXPECT_EQ(density_mass_within(message_density(msg), truth, kTruthRadiusM), hypotheses_mass_within(hypotheses, truth, kTruthRadiusM));
  }
}

TEST(Fidelity, ThinningCarriesTheTrueModeAsOneMinusOneMinusWToTheK) {
  // The instrument's self-check: over 400 messages per K, the share that carries at least one
  // point of the true mode is the sum over messages of 1 - (1 - w)^K, w the sender's truth mass
  // at sending, within 4 binomial standard deviations.
  ExchangeConfig config;
  Rng rng(23);
  const Eigen::Vector2d truth(1.0, 0.0);  // the true mode seen 1 m ahead
  for (const int k : {2, 4, 8, 16}) {
    config.set_size(k);
    double expected = 0.0, variance = 0.0;
    int carried = 0;
    for (int m = 0; m < 400; ++m) {
      const ParticleSet a = minority_set(1000, 0.05 + 0.1 * (m % 4), rng);
      std::vector<Eigen::Vector2d> hypotheses;
      const auto msg = compress_belief(MethodId::of<Thinning>(), a, 1.0, 0.0, 0, 1, 0.0, config, rng, &hypotheses);
      const double w = hypotheses_mass_within(hypotheses, truth, kTruthRadiusM);
      const double p = 1.0 - std::pow(1.0 - w, k);
      expected += p, variance += p * (1.0 - p);
      carried += density_mass_within(message_density(msg), truth, kTruthRadiusM) > 0.0;
    }
    EXPECT_NEAR(carried, expected, 4.0 * std::sqrt(variance)) << "K = " << k;
  }
}

TEST(Fidelity, ReceiverMassCountsPoseAndHeading) {
  ParticleSet p(4);
  p.set(0, {0.1, 0.1, 0.1});   // near in both
  p.set(1, {0.1, 0.1, 1.0});   // heading off
  p.set(2, {1.0, 0.0, 0.0});   // position off
  p.set(3, {0.0, 0.0, -0.2});  // near
  p.weight = {0.1, 0.2, 0.3, 0.4};
  EXPECT_NEAR(pose_mass_near(p, {0, 0, 0}), 0.5, 1e-12);
}

}  // namespace
}  // namespace cmcl::localization
