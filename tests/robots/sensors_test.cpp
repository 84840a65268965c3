#include "cmcl/robots/camera.hpp"
#include "cmcl/robots/lidar.hpp"
#include "cmcl/robots/odometry.hpp"
#include "cmcl/robots/robot_body.hpp"
#include "cmcl/world/box2d_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace cmcl::robots {
namespace {

/// A 6 x 4 m room of thin two-sided segments, and a pillar, built from segments we can intersect exactly.
struct SegmentWorld {
  std::vector<world::Segment> segments{{{0, 0}, {6, 0}}, {{6, 0}, {6, 4}},     {{6, 4}, {0, 4}},
                                       {{0, 4}, {0, 0}}, {{3, 1}, {3.5, 1.8}}, {{3.5, 1.8}, {2.6, 2.2}}};
  b2World physics{b2Vec2(0, 0)};
  SegmentWorld() {
    b2BodyDef def;
    b2Body* body = physics.CreateBody(&def);
    for (const auto& s : segments) {
      b2EdgeShape edge;
      edge.SetTwoSided(b2Vec2(float(s.a.x()), float(s.a.y())), b2Vec2(float(s.b.x()), float(s.b.y())));
      body->CreateFixture(&edge, 0.0f);
    }
    rays = std::make_unique<world::RayCaster>(physics);
  }
  std::unique_ptr<world::RayCaster> rays;  ///< over the segments; robots added later are tested apart
  /// Exact ray/segment oracle: distance to the first crossing, or infinity.
  double oracle(const Eigen::Vector2d& o, double angle) const {
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : segments) {
      const Eigen::Vector2d e = s.b - s.a;
      const double denom = d.x() * e.y() - d.y() * e.x();
      if (std::abs(denom) < 1e-12) continue;
      const Eigen::Vector2d w = s.a - o;
      const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
      const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
      if (t >= 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    return best;
  }
};

TEST(Lidar, MatchesAnExactRaySegmentOracle) {
  SegmentWorld w;
  LidarConfig config;
  config.noise_m = 0.0;
  config.range_max_m = 5.0;
  Rng rng(1);
  for (const Pose2 pose : {Pose2{1.0, 1.0, 0.3}, Pose2{5.0, 3.0, -2.0}, Pose2{2.0, 3.5, 3.1}}) {
    const Scan scan = simulate_scan(*w.rays, nullptr, pose, config, rng, rng);
    ASSERT_EQ(scan.ranges_m.size(), 667u);
    int hits = 0;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double expected =
          w.oracle(pose.translation(), pose.theta + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad);
      if (expected <= config.range_max_m) {
        ASSERT_EQ(scan.hit[i], 1) << i;
        EXPECT_NEAR(scan.ranges_m[i], expected, 2e-5) << "beam " << i;
        ++hits;
      } else {
        EXPECT_EQ(scan.hit[i], 0);
        EXPECT_FLOAT_EQ(scan.ranges_m[i], 5.0f);
      }
    }
    EXPECT_GT(hits, 300);
  }
}

TEST(Lidar, BeamGeometryAndFieldOfView) {
  LidarConfig full;
  const Scan a = empty_scan(full);
  EXPECT_DOUBLE_EQ(a.angle_min_rad, -std::numbers::pi);
  EXPECT_NEAR(a.angle_increment_rad * 180 / std::numbers::pi, 0.5397, 1e-4);  // 0.54 deg
  LidarConfig partial;
  partial.fov_rad = 300.0 * std::numbers::pi / 180.0;
  partial.beams = 556;
  const Scan b = empty_scan(partial);
  EXPECT_NEAR(b.angle_min_rad + (partial.beams - 1) * b.angle_increment_rad, 0.5 * partial.fov_rad, 1e-12);
}

TEST(Lidar, SeesOtherRobotsButNotItself) {
  SegmentWorld w;
  const RobotBody self(w.physics, BodyConfig{}, {1.0, 0.5, 0.0});
  const RobotBody other(w.physics, BodyConfig{}, {2.0, 0.5, 0.0});
  LidarConfig config;
  config.noise_m = 0.0;
  Rng rng(2);
  const Scan scan = simulate_scan(*w.rays, self.body(), self.pose(), config, rng, rng);
  const std::size_t forward = 333;  // angle_min = -pi, so beam 333.5 points along +x
  EXPECT_NEAR(scan.angle_min_rad + forward * scan.angle_increment_rad, -0.5 * scan.angle_increment_rad, 1e-12);
  EXPECT_NEAR(scan.ranges_m[forward], 1.0 - 0.16, 1e-3);  // the other robot's back face
  EXPECT_NEAR(scan.ranges_m[0], 1.0, 1e-3);               // the wall behind at x = 0, not its own body
}

TEST(Lidar, RangeNoiseHasTheConfiguredSpread) {
  SegmentWorld w;
  LidarConfig config;
  config.noise_m = 0.05;
  config.beams = 1;  // one beam along -pi: the wall at x = 0, 1 m away
  Rng rng(3);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e = simulate_scan(*w.rays, nullptr, {1.0, 2.0, 0.0}, config, rng, rng).ranges_m[0] - 1.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.05, 0.05 * 4 / std::sqrt(2.0 * n));
}

/// Half-width of a 4.5-sigma interval of a binomial count's mean, n trials of probability p.
double binomial_tolerance(double n, double p) { return 4.5 * std::sqrt(n * p * (1 - p)); }

TEST(Lidar, RangeProportionalNoiseAddsToTheFixedPart) {
  SegmentWorld w;
  LidarConfig config;
  config.noise_m = 0.01;
  config.noise_rel = 0.02;
  config.beams = 1;  // along -pi: the wall 3 m away
  Rng rng(6);
  double sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) sum2 += std::pow(simulate_scan(*w.rays, nullptr, {3.0, 2.0, 0.0}, config, rng, rng).ranges_m[0] - 3.0, 2);
  const double sigma = 0.01 + 0.02 * 3.0;
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, sigma * 4 / std::sqrt(2.0 * n));
}

TEST(Lidar, NoReturnsInsideABlockedSector) {
  SegmentWorld w;
  LidarConfig config;
  config.noise_m = 0.0;
  // Behind the robot (the paper's arm: 300 deg left), and one sector wrapping through 0 deg.
  config.faults.blocked_sectors = {{150.0, 210.0}, {350.0, 5.0}};
  Rng rng(7), faults(8);
  const Scan scan = simulate_scan(*w.rays, nullptr, {3.0, 0.5, 0.4}, config, rng, faults);
  int blocked = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    double deg =
        std::fmod((scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad) * 180.0 / std::numbers::pi + 360.0, 360.0);
    const bool inside = (deg >= 150.0 && deg < 210.0) || deg >= 350.0 || deg < 5.0;
    // The room's walls are everywhere within 12 m: every beam outside the sectors returns.
    EXPECT_EQ(scan.hit[i], inside ? 0 : 1) << i << " at " << deg << " deg";
    if (inside) {
      EXPECT_FLOAT_EQ(scan.ranges_m[i], static_cast<float>(config.range_max_m));
    }
    blocked += inside;
  }
  EXPECT_NEAR(blocked, 667.0 * 75.0 / 360.0, 2.0);
  EXPECT_TRUE(in_sector({350.0, 5.0}, -0.05));
  EXPECT_TRUE(in_sector({350.0, 5.0}, 2.0 * std::numbers::pi + 0.05));
  EXPECT_FALSE(in_sector({350.0, 5.0}, 0.1));
  EXPECT_TRUE(in_sector({0.0, 360.0}, 1.0));
}

TEST(Lidar, FaultsAtTheirRatesAndTheOtherBeamsAsWithoutThem) {
  SegmentWorld w;
  LidarConfig clean;
  clean.noise_m = 0.02;
  LidarConfig faulty = clean;
  faulty.faults.dropout_probability = 0.1;
  faulty.faults.max_range_probability = 0.05;
  faulty.faults.short_return_probability = 0.2;
  Rng rng_clean(9), rng_faulty(9), faults(10);
  int beams = 0, dropped = 0, max_range = 0, short_returns = 0;
  for (int k = 0; k < 30; ++k) {
    const Pose2 pose{1.0 + 0.1 * k, 0.5 + 0.1 * k, 0.2 * k};
    const Scan a = simulate_scan(*w.rays, nullptr, pose, clean, rng_clean, faults);
    const Scan b = simulate_scan(*w.rays, nullptr, pose, faulty, rng_faulty, faults);
    for (std::size_t i = 0; i < a.ranges_m.size(); ++i) {
      ASSERT_EQ(a.hit[i], 1);  // every beam of the room hits a wall
      ++beams;
      if (b.hit[i] == 0) {
        ++dropped;
        EXPECT_FLOAT_EQ(b.ranges_m[i], 12.0f);
      } else if (b.ranges_m[i] == 12.0f) {
        ++max_range;
      } else if (b.ranges_m[i] != a.ranges_m[i]) {
        ++short_returns;
        EXPECT_LT(b.ranges_m[i], a.ranges_m[i] + 0.2f) << i;  // below the true range (plus the noise a carries)
      }
    }
  }
  EXPECT_NEAR(dropped, beams * 0.1, binomial_tolerance(beams, 0.1));
  EXPECT_NEAR(max_range, beams * 0.05, binomial_tolerance(beams, 0.05));
  EXPECT_NEAR(short_returns, beams * 0.2, binomial_tolerance(beams, 0.2));
}

struct CameraScene {
  SegmentWorld w;
  RobotBody observer{w.physics, BodyConfig{}, {1.0, 2.0, 0.0}};
};

TEST(Camera, FieldOfViewRangeAndOcclusion) {
  CameraScene s;
  const CameraConfig config;
  const auto visible = [&](Pose2 target_pose, const CameraConfig& c) {
    const RobotBody target(s.w.physics, BodyConfig{}, target_pose);
    const bool seen = can_see(*s.w.rays, s.observer.body(), target.body(), s.observer.pose(), target.pose(), c);
    s.w.physics.DestroyBody(const_cast<b2Body*>(target.body()));
    return seen;
  };
  EXPECT_TRUE(visible({2.5, 2.0, 1.0}, config));                                   // straight ahead
  EXPECT_TRUE(visible({1.0 + std::cos(0.85), 2.0 + std::sin(0.85), 0}, config));   // 48.7 deg: inside 51 deg
  EXPECT_FALSE(visible({1.0 + std::cos(0.92), 2.0 + std::sin(0.92), 0}, config));  // 52.7 deg: outside
  EXPECT_FALSE(visible({0.5, 2.0, 0.0}, config));                                  // behind
  CameraConfig short_range = config;
  short_range.range_max_m = 1.0;
  EXPECT_FALSE(visible({2.5, 2.0, 0.0}, short_range));
  // Behind the pillar segment from (3.5, 1.8) to (2.6, 2.2): the line of sight at y ~ 2 crosses it.
  EXPECT_FALSE(visible({4.5, 2.0, 0.0}, config));
}

TEST(Camera, NoiseIsZeroMeanWithRangeDependentSpread) {
  CameraScene s;
  const RobotBody target(s.w.physics, BodyConfig{}, {2.8, 2.6, 0.0});
  const CameraConfig config;
  const auto truth = relative_range_bearing(s.observer.pose(), target.pose());
  Rng rng(4);
  const int n = 4000;
  double sr = 0, sr2 = 0, sb = 0, sb2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto m = detect(*s.w.rays, s.observer.body(), target.body(), s.observer.pose(), target.pose(), config, rng);
    ASSERT_TRUE(m);
    sr += m->range_m - truth.range_m, sr2 += std::pow(m->range_m - truth.range_m, 2);
    sb += m->bearing_rad - truth.bearing_rad, sb2 += std::pow(m->bearing_rad - truth.bearing_rad, 2);
  }
  const double sigma_r = 0.05 * truth.range_m;
  EXPECT_NEAR(sr / n, 0.0, 4 * sigma_r / std::sqrt(n));  // not the original's half-normal bias
  EXPECT_NEAR(std::sqrt(sr2 / n), sigma_r, 4 * sigma_r / std::sqrt(2.0 * n));
  EXPECT_NEAR(sb / n, 0.0, 4 * 0.03 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sb2 / n), 0.03, 4 * 0.03 / std::sqrt(2.0 * n));
}

TEST(Camera, TheOriginalsRangeErrorIsHalfNormal) {
  // r + |N(0, (0.05 r)^2)| (docs/original.md, B6): never short, mean excess 0.05 r sqrt(2 / pi).
  CameraScene s;
  const RobotBody target(s.w.physics, BodyConfig{}, {2.8, 2.6, 0.0});
  CameraConfig config;
  config.half_normal_range = true;
  const auto truth = relative_range_bearing(s.observer.pose(), target.pose());
  Rng rng(6);
  const int n = 4000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto m = detect(*s.w.rays, s.observer.body(), target.body(), s.observer.pose(), target.pose(), config, rng);
    ASSERT_TRUE(m);
    ASSERT_GE(m->range_m, truth.range_m);
    sum += m->range_m - truth.range_m;
  }
  const double sigma_r = 0.05 * truth.range_m;
  EXPECT_NEAR(sum / n, sigma_r * std::sqrt(2.0 / std::numbers::pi), 4 * sigma_r * std::sqrt(1.0 - 2.0 / std::numbers::pi) / std::sqrt(n));
}

TEST(Camera, MissesAndPhantomsAtTheirRates) {
  CameraConfig config;
  config.faults.miss_probability = 0.3;
  config.faults.false_detection_rate_hz = 1.0;  // at 5 Hz: one frame in five
  Rng faults(11);
  const int frames = 20000;
  int kept = 0, phantoms = 0;
  for (int f = 0; f < frames; ++f) {
    kept += detection_kept(config, faults);
    if (const auto p = false_detection(config, 1, 3, faults)) {
      ++phantoms;
      EXPECT_TRUE(p->target == 0 || p->target == 2);
      EXPECT_GE(p->seen.range_m, 0.0);
      EXPECT_LT(p->seen.range_m, config.range_max_m);
      EXPECT_LE(std::abs(p->seen.bearing_rad), 0.5 * config.fov_rad);
    }
  }
  EXPECT_NEAR(kept, frames * 0.7, binomial_tolerance(frames, 0.7));
  EXPECT_NEAR(phantoms, frames * 0.2, binomial_tolerance(frames, 0.2));
  // The defaults draw nothing: the stream is untouched.
  Rng untouched(11);
  EXPECT_TRUE(detection_kept(CameraConfig{}, untouched));
  EXPECT_FALSE(false_detection(CameraConfig{}, 0, 2, untouched));
  EXPECT_EQ(untouched.uniform01(), Rng(11).uniform01());
}

TEST(Odometry, ScaleErrorMultipliesTheIncrements) {
  OdometryConfig config;
  config.alpha = {0.0, 0.0, 0.0};
  config.faults.scale_error = {0.05, -0.1, 0.02};
  Odometry odom(config, {0, 0, 0}, Rng(12));
  for (int i = 1; i <= 100; ++i) odom.update({0.04 * i, 0.0, 0.0});  // 4 m straight ahead
  EXPECT_NEAR(odom.pose().x, 4.0 * 1.05, 1e-9);
  EXPECT_NEAR(odom.pose().y, 0.0, 1e-12);
  Odometry turning(config, {0, 0, 0}, Rng(12));
  for (int i = 1; i <= 100; ++i) turning.update({0.0, 0.0, 0.01 * i});  // a 1 rad turn in place
  EXPECT_NEAR(turning.pose().theta, 1.02, 1e-9);
}

TEST(Odometry, DriftVarianceGrowsWithDistanceNotWithSteps) {
  // Straight 4 m drive; forward error variance should be alpha^2 * 4 m whatever the step count.
  OdometryConfig config;
  for (const int steps : {40, 400}) {
    double sum = 0, sum2 = 0;
    const int runs = 2000;
    for (int k = 0; k < runs; ++k) {
      Odometry odom(config, {0, 0, 0}, Rng::stream(100, "odometry", static_cast<std::uint64_t>(k)));
      for (int i = 1; i <= steps; ++i) odom.update({4.0 * i / steps, 0.0, 0.0});
      const double e = odom.pose().x - 4.0;
      sum += e, sum2 += e * e;
    }
    const double var = sum2 / runs - std::pow(sum / runs, 2);
    const double expected = config.alpha[0] * config.alpha[0] * 4.0;
    EXPECT_NEAR(sum / runs, 0.0, 4 * std::sqrt(expected / runs)) << steps;
    EXPECT_NEAR(var, expected, expected * 4 * std::sqrt(2.0 / runs)) << steps;
  }
}

TEST(Odometry, NoMotionNoDrift) {
  Odometry odom(OdometryConfig{}, {1, 2, 0.5}, Rng(5));
  for (int i = 0; i < 100; ++i) odom.update({1, 2, 0.5});
  EXPECT_DOUBLE_EQ(odom.pose().x, 1.0);
  EXPECT_DOUBLE_EQ(odom.pose().theta, 0.5);
}

}  // namespace
}  // namespace cmcl::robots
