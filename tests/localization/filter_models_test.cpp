#include "cmcl/localization/beam_end_model.hpp"
#include "cmcl/localization/estimate.hpp"
#include "cmcl/localization/motion_model.hpp"
#include "cmcl/localization/particle_filter.hpp"
#include "cmcl/localization/resampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cmcl::localization {
namespace {

/// A 4 x 2 m map of 0.1 m cells with one occupied column at x in [2.0, 2.1); distances brute force.
LocalizationMap wall_map() {
  GridGeometry g{40, 20, 0.1, {0.0, 0.0}};
  std::vector<float> distance(800);
  std::vector<std::uint8_t> free(800);
  for (int r = 0; r < 20; ++r) {
    for (int c = 0; c < 40; ++c) {
      distance[static_cast<std::size_t>(r * 40 + c)] = static_cast<float>(0.1 * std::abs(c - 20));
      free[static_cast<std::size_t>(r * 40 + c)] = c != 20;
    }
  }
  return LocalizationMap(g, distance, free);
}

TEST(MotionModel, SampleMeanAndCovarianceMatchTheAnalyticValues) {
  // From the identity pose, the new pose is exactly the noisy control.
  const OmniMotionModel model;
  const Pose2 u{0.4, -0.1, 0.2};
  ParticleSet p(200000);
  Rng rng(3);
  std::vector<double> noise;
  model.sample(p, u, rng, noise);
  const double n = static_cast<double>(p.size());
  double mx = 0, my = 0, mt = 0;
  for (std::size_t i = 0; i < p.size(); ++i) mx += p.x[i], my += p.y[i], mt += p.theta[i];
  mx /= n, my /= n, mt /= n;
  double vx = 0, vy = 0, vt = 0, cxy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    vx += std::pow(p.x[i] - mx, 2), vy += std::pow(p.y[i] - my, 2), vt += std::pow(p.theta[i] - mt, 2);
    cxy += (p.x[i] - mx) * (p.y[i] - my);
  }
  vx /= n, vy /= n, vt /= n, cxy /= n;
  const double sx = 0.05 * 0.4, sy = 0.05 * 0.1, st = 0.05 * 0.2;
  EXPECT_NEAR(mx, 0.4, 4 * sx / std::sqrt(n));
  EXPECT_NEAR(my, -0.1, 4 * sy / std::sqrt(n));
  EXPECT_NEAR(mt, 0.2, 4 * st / std::sqrt(n));
  EXPECT_NEAR(vx, sx * sx, sx * sx * 4 * std::sqrt(2 / n));
  EXPECT_NEAR(vy, sy * sy, sy * sy * 4 * std::sqrt(2 / n));
  EXPECT_NEAR(vt, st * st, st * st * 4 * std::sqrt(2 / n));
  EXPECT_NEAR(cxy, 0.0, 4 * sx * sy / std::sqrt(n));
}

TEST(MotionModel, MovesInTheParticleFrame) {
  OmniMotionModel exact;
  exact.alpha = {0, 0, 0};
  ParticleSet p(1);
  p.set(0, {1.0, 1.0, std::numbers::pi / 2});
  Rng rng(1);
  std::vector<double> noise;
  exact.sample(p, {0.5, 0.2, 0.1}, rng, noise);
  EXPECT_NEAR(p.x[0], 1.0 - 0.2, 1e-12);
  EXPECT_NEAR(p.y[0], 1.5, 1e-12);
  EXPECT_NEAR(p.theta[0], std::numbers::pi / 2 + 0.1, 1e-12);
}

TEST(BeamEndModel, HandComputedFactors) {
  const LocalizationMap map = wall_map();
  BeamEndModelConfig config;  // sigma 0.5, clip 2.0
  const BeamEndModel model(map, config);
  // Robot at (1.05, 1.05) facing +x. Beam end points at x = 2.05 (in the wall cell: d = 0),
  // at x = 1.75 (cell 17: d = 0.3) and one off the map (counts as the clip distance 2.0).
  const BeamEndModel::Endpoints ends{{1.0f, 0.7f, 0.0f}, {0.0f, 0.0f, 5.0f}};
  const double expected = -(0.0 + 0.09 + 4.0) / 3.0 / (2 * 0.25);
  EXPECT_NEAR(model.log_factor({1.05, 1.05, 0.0}, ends), expected, 1e-6);
  // Turned by pi, a 0.5 m beam ends at x = 0.55 (cell 5): 1.5 m from the wall.
  const BeamEndModel::Endpoints one{{0.5f}, {0.0f}};
  EXPECT_NEAR(model.log_factor({1.05, 1.05, std::numbers::pi}, one), -(1.5 * 1.5) / (2 * 0.25), 1e-5);
  // Distances beyond the clip are clipped: the 1.5 m counts as 1.0.
  BeamEndModelConfig tight = config;
  tight.max_distance_m = 1.0;
  const BeamEndModel clipped(map, tight);
  EXPECT_NEAR(clipped.log_factor({1.05, 1.05, std::numbers::pi}, one), -1.0 / (2 * 0.25), 1e-6);
}

TEST(BeamEndModel, EndpointsSkipNoHitBeamsAndHonourMaxBeams) {
  const LocalizationMap map = wall_map();
  const std::vector<float> ranges{1.0f, 12.0f, 2.0f, 0.5f};
  const std::vector<std::uint8_t> valid{1, 0, 1, 1};
  const RangeScan scan{0.0, std::numbers::pi / 2, 12.0, ranges, valid};
  const auto all = BeamEndModel(map, {}).endpoints(scan);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_NEAR(all.x[1], -2.0f, 1e-6);
  EXPECT_NEAR(all.y[2], -0.5f, 1e-6);
  BeamEndModelConfig two;
  two.max_beams = 2;  // beams 0 and 2 of 4
  const auto ends = BeamEndModel(map, two).endpoints(scan);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_NEAR(ends.x[1], -2.0f, 1e-6);
  BeamEndModelConfig more;
  more.max_beams = 10;  // more than the scan has: every beam
  EXPECT_EQ(BeamEndModel(map, more).endpoints(scan).x, all.x);
}

TEST(BeamEndModel, MaxBeamsTakesEvenlySpacedBeams) {
  const LocalizationMap map = wall_map();
  const std::vector<float> ranges(667, 1.0f);
  const std::vector<std::uint8_t> valid(667, 1);
  const RangeScan scan{0.0, 2.0 * std::numbers::pi / 667, 12.0, ranges, valid};
  for (const int m : {1, 30, 60, 180, 666, 667}) {
    BeamEndModelConfig c;
    c.max_beams = m;
    const auto ends = BeamEndModel(map, c).endpoints(scan);
    ASSERT_EQ(ends.size(), static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) {  // beam floor(j 667 / m), at its angle
      const double a = (j * 667 / m) * scan.angle_increment_rad;
      EXPECT_NEAR(ends.x[static_cast<std::size_t>(j)], std::cos(a), 1e-6) << m << " " << j;
    }
  }
}

TEST(Resampling, KldBoundIsFoxsClosedForm) {
  KldConfig c;
  c.min_particles = 1;
  // ceil((k - 1) / (2 err) (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3), worked by hand.
  EXPECT_EQ(kld_bound(2, c, 100000), 20u);
  EXPECT_EQ(kld_bound(101, c, 100000), 1140u);
  EXPECT_EQ(kld_bound(1001, c, 100000), 10443u);
  c.err = 0.01, c.z = 2.33;
  EXPECT_EQ(kld_bound(11, c, 100000), 1164u);
  // Clamped to [min, max]; one bin or none needs the minimum (Fox; AMCL would take the maximum).
  c = KldConfig{};
  EXPECT_EQ(kld_bound(2, c, 10000), 500u);
  EXPECT_EQ(kld_bound(1001, c, 10000), 10000u);
  EXPECT_EQ(kld_bound(1, c, 10000), 500u);
  EXPECT_EQ(kld_bound(0, c, 300), 300u);
}

TEST(Resampling, KldDrawsTheMinimumForATightBeliefAndTheMaximumForASpreadOne) {
  KldConfig c;
  c.enabled = true;
  Rng rng(5);
  ParticleSet tight(4000), spread(4000), scratch;
  for (std::size_t i = 0; i < tight.size(); ++i) {
    tight.set(i, {1.1 + 0.01 * rng.normal(), 2.2 + 0.01 * rng.normal(), 0.05 + 0.01 * rng.normal()});
    spread.set(i, {rng.uniform(-25, 25), rng.uniform(-25, 25), rng.uniform(-3.1, 3.1)});
  }
  tight.normalize(), spread.normalize();
  kld_resample(tight, c, 10000, rng, scratch);
  EXPECT_EQ(tight.size(), 500u);
  kld_resample(spread, c, 10000, rng, scratch);
  EXPECT_EQ(spread.size(), 10000u);
  EXPECT_DOUBLE_EQ(spread.weight[0], 1e-4);
  // Two particles in different bins: once both are drawn, the bound of two bins.
  ParticleSet two(2);
  two.set(0, {0.1, 0.1, 0.0}), two.set(1, {5.1, 5.1, 0.0});
  two.weight = {0.75, 0.25};
  c.min_particles = 10;
  kld_resample(two, c, 10000, rng, scratch);
  EXPECT_EQ(two.size(), 20u);
  EXPECT_NEAR(static_cast<double>(std::count(two.x.begin(), two.x.end(), 0.1)), 15.0, 5.0);
}

TEST(Resampling, LowVarianceIsUnbiasedAndKeepsCountsTight) {
  const std::vector<double> w{0.025, 0.2, 0.075, 0.15, 0.05, 0.025, 0.2, 0.075, 0.15, 0.05};
  const std::size_t n = w.size();
  const double nd = static_cast<double>(n);
  Rng rng(9);
  std::vector<double> mean_count(n, 0.0);
  const int trials = 20000;
  for (int t = 0; t < trials; ++t) {
    ParticleSet p(n), scratch;
    for (std::size_t i = 0; i < n; ++i) {
      p.x[i] = static_cast<double>(i);
      p.weight[i] = w[i];
    }
    low_variance_resample(p, rng, scratch);
    std::vector<int> count(n, 0);
    for (double x : p.x) ++count[static_cast<std::size_t>(x)];
    for (std::size_t k = 0; k < n; ++k) {
      // Systematic resampling: each particle's count is the floor or the ceiling of N w.
      EXPECT_GE(count[k], std::floor(w[k] * nd - 1e-9));
      EXPECT_LE(count[k], std::ceil(w[k] * nd + 1e-9));
      mean_count[k] += count[k];
    }
    for (double v : p.weight) ASSERT_DOUBLE_EQ(v, 0.1);
  }
  // Unbiased: E[count] = N w, within 4 standard errors (each count varies by at most 1).
  for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(mean_count[k] / trials, w[k] * nd, 4 * 0.5 / std::sqrt(trials));
}

TEST(Resampling, EffectiveSizeGate) {
  ParticleSet p(100), scratch;
  Rng rng(1);
  EXPECT_NEAR(p.effective_size(), 100.0, 1e-9);
  EXPECT_FALSE(resample_if_needed(p, 0.5, rng, scratch));
  // Half the weight on 60 particles, half on 40: N_eff = 1 / (60 (1/120)^2 + 40 (1/80)^2) = 96.
  for (std::size_t i = 0; i < 100; ++i) p.weight[i] = i < 60 ? 1.0 / 120 : 1.0 / 80;
  EXPECT_NEAR(p.effective_size(), 96.0, 1e-9);
  EXPECT_FALSE(resample_if_needed(p, 0.5, rng, scratch));
  for (std::size_t i = 0; i < 100; ++i) p.weight[i] = i < 40 ? 1.0 / 40 : 0.0;
  EXPECT_NEAR(p.effective_size(), 40.0, 1e-9);
  EXPECT_TRUE(resample_if_needed(p, 0.5, rng, scratch));
  for (double x : p.weight) EXPECT_DOUBLE_EQ(x, 0.01);
}

TEST(Estimate, WeightedMeanWithCircularHeading) {
  ParticleSet p(4);
  p.set(0, {1, 0, std::numbers::pi - 0.1});
  p.set(1, {3, 0, -std::numbers::pi + 0.1});
  p.set(2, {1, 2, std::numbers::pi - 0.1});
  p.set(3, {3, 2, -std::numbers::pi + 0.1});
  const auto e = weighted_mean(p);
  EXPECT_NEAR(e.pose.x, 2.0, 1e-12);
  EXPECT_NEAR(e.pose.y, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(e.pose.theta), std::numbers::pi, 1e-12);  // not 0: the headings straddle pi
  EXPECT_NEAR(e.covariance_xy(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(e.covariance_xy(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(e.circular_variance, 1.0 - std::cos(0.1), 1e-12);
}

TEST(Estimate, ModeFindsTheHeaviestCluster) {
  ParticleSet p(300);
  Rng rng(4);
  for (std::size_t i = 0; i < 300; ++i) {
    const bool big = i < 200;
    p.set(i, {(big ? 5.0 : -5.0) + 0.1 * rng.normal(), 0.1 * rng.normal(), big ? 0.3 : -2.0});
  }
  const Pose2 mode = mode_estimate(p);
  EXPECT_NEAR(mode.x, 5.0, 0.05);
  EXPECT_NEAR(mode.theta, 0.3, 1e-9);
  EXPECT_NEAR(weighted_mean(p).pose.x, 5.0 / 3, 0.05);  // the mean lies between the modes
}

TEST(Estimate, BeliefShapeCountsModesAndMeasuresTheSpread) {
  // 600 particles at x = -2.5 and 380 at +2.5 (0.1 m spread), 20 stray ones far apart: two modes.
  ParticleSet p(1000);
  Rng rng(5);
  for (std::size_t i = 0; i < 1000; ++i) {
    const double x = i < 600 ? -2.5 : i < 980 ? 2.5 : 40.0 + 3.0 * static_cast<double>(i - 980);
    p.set(i, {x + 0.1 * rng.normal(), 0.1 * rng.normal(), 0.0});
  }
  p.reset_weights();
  const BeliefShape shape = belief_shape(p);
  EXPECT_EQ(shape.modes, 2);  // each stray particle is 0.1 % of the weight, a cluster of its own below 5 %
  EXPECT_NEAR(shape.n_eff, 1000.0, 1e-9);
  EXPECT_NEAR(shape.spread_m, std::sqrt(weighted_mean(p).covariance_xy.trace()), 1e-12);
  // Weights decide: the +2.5 cluster at 4 % of the weight is no mode; n_eff follows the weights.
  for (std::size_t i = 0; i < 1000; ++i) p.weight[i] = i < 600 ? 0.96 / 600 : i < 980 ? 0.04 / 380 : 0.0;
  const BeliefShape one = belief_shape(p);
  EXPECT_EQ(one.modes, 1);
  EXPECT_NEAR(one.n_eff, 1.0 / (600 * std::pow(0.96 / 600, 2) + 380 * std::pow(0.04 / 380, 2)), 1e-6);
  // A single tight blob.
  for (std::size_t i = 0; i < 1000; ++i) p.set(i, {0.1 * rng.normal(), 0.1 * rng.normal(), 0.0});
  p.reset_weights();
  EXPECT_EQ(belief_shape(p).modes, 1);
  EXPECT_NEAR(belief_shape(p).spread_m, 0.1 * std::sqrt(2.0), 0.01);
}

TEST(ParticleFilter, HypothesesPriorIsAWeightedMixture) {
  const LocalizationMap map = wall_map();
  FilterConfig config;
  config.particles = 4000;
  ParticleFilter filter(map, config, Rng(6));
  filter.init_hypotheses({{1.0, 1.0, 0.0}, {3.0, 1.0, 1.0}}, {3.0, 1.0}, {0.05, 0.05, 0.02});
  const ParticleSet& p = filter.particles();
  double near_first = 0;
  for (std::size_t i = 0; i < p.size(); ++i) near_first += p.x[i] < 2.0;
  EXPECT_NEAR(near_first / 4000, 0.75, 4.5 * std::sqrt(0.75 * 0.25 / 4000));
  EXPECT_EQ(belief_shape(p).modes, 2);
  EXPECT_THROW(filter.init_hypotheses({}, {}, {0.1, 0.1, 0.1}), std::invalid_argument);
}

TEST(ParticleFilter, TriggerDistancesGatePrediction) {
  const LocalizationMap map = wall_map();
  FilterConfig config;
  config.particles = 100;
  ParticleFilter filter(map, config, Rng(5));
  filter.init_tracking({1.0, 1.0, 0.0}, {0.05, 0.05, 0.02});
  EXPECT_FALSE(filter.on_odometry({0, 0, 0}));          // reference only
  EXPECT_FALSE(filter.on_odometry({0.03, 0.03, 0.0}));  // 0.042 m < 0.05 m
  const std::vector<float> ranges{1.0f};
  const std::vector<std::uint8_t> valid{1};
  EXPECT_FALSE(filter.on_scan({0.0, 0.1, 12.0, ranges, valid}));  // nothing predicted yet
  EXPECT_TRUE(filter.on_odometry({0.04, 0.04, 0.0}));
  EXPECT_TRUE(filter.on_scan({0.0, 0.1, 12.0, ranges, valid}));
  EXPECT_FALSE(filter.on_scan({0.0, 0.1, 12.0, ranges, valid}));  // one correction per prediction
  EXPECT_FALSE(filter.on_odometry({0.04, 0.04, 0.049}));
  EXPECT_TRUE(filter.on_odometry({0.04, 0.04, -0.06}));  // rotation trigger, relative to the last predict
}

TEST(ParticleFilter, GlobalInitIsUniformOverFreeCells) {
  const LocalizationMap map = wall_map();
  FilterConfig config;
  config.particles = 20000;
  ParticleFilter filter(map, config, Rng(6));
  filter.init_global();
  int left = 0;
  for (std::size_t i = 0; i < filter.particles().size(); ++i) {
    ASSERT_TRUE(map.is_free(filter.particles().x[i], filter.particles().y[i]));
    left += filter.particles().x[i] < 2.0;
  }
  EXPECT_NEAR(left / 20000.0, 20.0 / 39.0, 0.015);  // 20 of the 39 free columns lie left of the wall
}

TEST(ParticleFilter, TheKeptEstimateFollowsEveryChange) {
  // After each way the particles can change, the estimate is that of the particles as they are.
  const LocalizationMap map = wall_map();
  FilterConfig config;
  config.particles = 500;
  ParticleFilter filter(map, config, Rng(8));
  const auto expect_current = [&](const char* after) {
    const PoseEstimate kept = filter.estimate(), fresh = weighted_mean(filter.particles());
    EXPECT_EQ(kept.pose.x, fresh.pose.x) << after;
    EXPECT_EQ(kept.pose.y, fresh.pose.y) << after;
    EXPECT_EQ(kept.pose.theta, fresh.pose.theta) << after;
    EXPECT_EQ(kept.covariance_xy, fresh.covariance_xy) << after;
    EXPECT_EQ(kept.circular_variance, fresh.circular_variance) << after;
  };
  const std::vector<float> ranges{0.9f, 1.3f, 0.4f, 2.0f};
  const std::vector<std::uint8_t> valid{1, 1, 1, 1};
  filter.init_global();
  expect_current("init_global");
  filter.init_tracking({1.0, 1.0, 0.3}, {0.1, 0.1, 0.1});
  expect_current("init_tracking");
  filter.predict({0.1, 0.0, 0.05});
  expect_current("predict");
  filter.correct({-0.5, 0.3, 12.0, ranges, valid});
  expect_current("correct");
  filter.particles_mut().weight[0] *= 100.0;
  expect_current("particles_mut");
  filter.normalize_and_maybe_resample();
  expect_current("normalize_and_maybe_resample");
  filter.resample_now();
  expect_current("resample_now");
  filter.init_hypotheses({{3.0, 1.0, 1.0}}, {1.0}, {0.05, 0.05, 0.02});
  expect_current("init_hypotheses");
  filter.on_odometry({0, 0, 0});  // the reference pose
  EXPECT_TRUE(filter.on_odometry({0.2, 0.0, 0.0}));
  expect_current("on_odometry");
  EXPECT_TRUE(filter.on_scan({-0.5, 0.3, 12.0, ranges, valid}));
  expect_current("on_scan");
}

TEST(ParticleFilter, WeightsDoNotDependOnThreadCount) {
  const LocalizationMap map = wall_map();
  const std::vector<float> ranges{0.9f, 1.3f, 0.4f, 2.0f};
  const std::vector<std::uint8_t> valid{1, 1, 1, 1};
  std::vector<double> reference;
  for (int threads : {1, 2, 3}) {
    FilterConfig config;
    config.particles = 5000;
    config.threads = threads;
    ParticleFilter filter(map, config, Rng(7));
    filter.init_global();
    filter.predict({0.1, 0.0, 0.05});
    filter.correct({-0.5, 0.3, 12.0, ranges, valid});
    if (reference.empty()) {
      reference = filter.particles().weight;
    } else {
      EXPECT_EQ(filter.particles().weight, reference) << threads;
    }
  }
}

}  // namespace
}  // namespace cmcl::localization
