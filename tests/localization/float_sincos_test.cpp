#include "cmcl/localization/float_sincos.hpp"
#include "cmcl/core/random.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace cmcl::localization {
namespace {

/// Each of `theta`'s floats against float(std::cos) and float(std::sin), bit for bit.
void expect_library_bits(const std::vector<double>& theta) {
  std::vector<float> c(theta.size()), s(theta.size());
  float_cos_sin(theta.data(), theta.size(), c.data(), s.data());
  for (std::size_t i = 0; i < theta.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint32_t>(c[i]), std::bit_cast<std::uint32_t>(static_cast<float>(std::cos(theta[i])))) << theta[i];
    ASSERT_EQ(std::bit_cast<std::uint32_t>(s[i]), std::bit_cast<std::uint32_t>(static_cast<float>(std::sin(theta[i])))) << theta[i];
  }
}

TEST(FloatCosSin, GivesTheLibrarysFloatsOverEveryHeading) {
  Rng rng(3);
  std::vector<double> theta;
  for (int i = 0; i < 2000000; ++i) theta.push_back(rng.uniform(-std::numbers::pi, std::numbers::pi));
  for (int i = 0; i < 200000; ++i) theta.push_back(rng.uniform(-12.0, 12.0));  // beyond the reduced range too
  expect_library_bits(theta);
}

TEST(FloatCosSin, GivesTheLibrarysFloatsAtQuadrantEdgesAndSpecialValues) {
  const double pi = std::numbers::pi, inf = std::numeric_limits<double>::infinity();
  std::vector<double> theta{0.0, -0.0, 1e-300, -1e-300, 1e-9, inf, -inf, 1e300, std::numeric_limits<double>::denorm_min()};
  for (int k = -8; k <= 8; ++k) {
    // Every multiple of pi/4 and its neighbours: the reduction's quadrant switches there.
    double t = k * pi / 4;
    for (int step = 0; step < 64; ++step) {
      theta.push_back(t);
      theta.push_back(-t);
      t = std::nextafter(t, inf);
    }
  }
  // Odd sizes: the blocks' ends.
  for (const std::size_t n : {1u, 3u, 255u, 256u, 257u}) {
    const std::vector<double> some(theta.begin(), theta.begin() + static_cast<std::ptrdiff_t>(n));
    expect_library_bits(some);
  }
  expect_library_bits(theta);
  std::vector<float> c(1), s(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  float_cos_sin(&nan, 1, c.data(), s.data());
  EXPECT_TRUE(std::isnan(c[0]) && std::isnan(s[0]));
}

}  // namespace
}  // namespace cmcl::localization
