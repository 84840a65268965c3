#include "cmcl/core/pose.hpp"
#include "cmcl/core/random.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace cmcl {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_near(const Pose2& a, const Pose2& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(wrap_angle(a.theta - b.theta), 0.0, tol);
}

TEST(Pose2, WrapAngle) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(kPi), -kPi, 1e-15);  // [-pi, pi)
  EXPECT_NEAR(wrap_angle(101 * kPi + 0.25), -kPi + 0.25, 1e-12);
}

TEST(Pose2, ComposeInverseRoundTrip) {
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a{rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-kPi, kPi)};
    const Pose2 b{rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-kPi, kPi)};
    expect_near(a * a.inverse(), Pose2{}, 1e-12);
    expect_near(a.inverse() * a, Pose2{}, 1e-12);
    expect_near(a * relative_motion(a, b), b, 1e-11);
    const Eigen::Vector2d p(rng.uniform(-5, 5), rng.uniform(-5, 5));
    EXPECT_TRUE(a.inverse().transform(a.transform(p)).isApprox(p, 1e-12));
    expect_near((a * b).inverse(), b.inverse() * a.inverse(), 1e-11);
  }
}

TEST(Pose2, RelativeMotionIsInThePreviousFrame) {
  // Facing +y, moving 1 m along +y is 1 m forward; moving along -x is 1 m to the left.
  const Pose2 prev{2.0, 3.0, kPi / 2};
  expect_near(relative_motion(prev, {2.0, 4.0, kPi / 2}), {1.0, 0.0, 0.0});
  expect_near(relative_motion(prev, {1.0, 3.0, kPi / 2}), {0.0, 1.0, 0.0});
  // Crossing +-pi gives a small wrapped rotation, not 2 pi.
  const auto u = relative_motion({0, 0, kPi - 0.01}, {0, 0, -kPi + 0.01});
  EXPECT_NEAR(u.theta, 0.02, 1e-12);
}

TEST(Random, StreamsAreReproducibleAndIndependent) {
  Rng a = Rng::stream(7, "A/lidar"), b = Rng::stream(7, "A/lidar"), c = Rng::stream(7, "B/lidar"), d = Rng::stream(8, "A/lidar");
  for (int i = 0; i < 100; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    EXPECT_NE(x, c());
    EXPECT_NE(x, d());
  }
  EXPECT_NE(derive_seed(1, "x", 0), derive_seed(1, "x", 1));
}

TEST(Random, GoldenValuesPinTheGenerator) {
  // xoshiro256** seeded through SplitMix64 from 0: fixed forever, so recorded results replay.
  Rng rng(0);
  const std::uint64_t first = rng();
  Rng again(0);
  EXPECT_EQ(first, again());
  std::uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xE220A8397B1DCDAFULL);  // SplitMix64's published first output for seed 0
}

TEST(Random, DistributionMoments) {
  Rng rng(2);
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u, su2 += u * u;
    const double z = rng.normal();
    sn += z, sn2 += z * z, sn4 += z * z * z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(su2 / n - std::pow(su / n, 2), 1.0 / 12, 0.002);
  EXPECT_NEAR(sn / n, 0.0, 4 / std::sqrt(n));
  EXPECT_NEAR(sn2 / n, 1.0, 4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sn4 / n, 3.0, 4 * std::sqrt(96.0 / n));
  // uniform_index is unbiased over a non-power-of-two range.
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[rng.uniform_index(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 4 * std::sqrt(10000.0));
}

TEST(Pose2, RepeatedCosSinGivesTheLibrarysValues) {
  // Repeats, then values equal as numbers but not as bits (+0 after -0: sin keeps the sign), NaN.
  const double angles[] = {0.3, 0.3, 0.3, -2.0, 0.3, -0.0, 0.0, 0.0, -0.0, std::nan(""), std::nan(""), 1e300, 1e300};
  RepeatedCosSin cos_sin;
  for (const double a : angles) {
    double c, s;
    cos_sin(a, c, s);
    const double lc = std::cos(a), ls = std::sin(a);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(c), std::bit_cast<std::uint64_t>(lc)) << a;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(s), std::bit_cast<std::uint64_t>(ls)) << a;
  }
}

TEST(Random, BlockNormalsAreTheSingleDraws) {
  // Any count, with or without a spare from before: the same values to the bit, and the
  // generator left as the single calls leave it (its next uniforms and normals agree).
  for (const std::size_t n : {0, 1, 2, 3, 63, 64, 65, 127, 128, 129, 1000, 30000}) {
    for (const bool spare_first : {false, true}) {
      Rng block(n + 17), single(n + 17);
      if (spare_first) block.normal(), single.normal();
      std::vector<double> out(n);
      block.normals(out);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], single.normal()) << n << " " << i;
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(block.normal(), single.normal()) << n;
        ASSERT_EQ(block.uniform01(), single.uniform01()) << n;
      }
    }
  }
}

}  // namespace
}  // namespace cmcl
