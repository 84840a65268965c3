#include "cmcl/eval/report.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cmcl::eval {
namespace {

TEST(WilsonInterval, MatchesTheClosedFormAndItsKnownValues) {
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 5e-5);  // symmetric about 1/2
  EXPECT_NEAR(half.hi, 0.7634, 5e-5);
  const Interval eight = wilson_interval(8, 10);
  EXPECT_NEAR(eight.lo, 0.4902, 5e-5);
  EXPECT_NEAR(eight.hi, 0.9433, 5e-5);
  // No success in n runs: [0, z^2 / (n + z^2)]; all successes mirror it.
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const Interval none = wilson_interval(0, 17), all = wilson_interval(17, 17);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, z2 / (17.0 + z2), 1e-12);
  EXPECT_NEAR(all.lo, 1.0 - none.hi, 1e-12);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).lo));
  // Many runs: close to the normal approximation p +- z sqrt(p (1 - p) / n).
  const Interval big = wilson_interval(500, 1000);
  EXPECT_NEAR(big.hi - big.lo, 2.0 * 1.959963984540054 * std::sqrt(0.25 / 1000.0), 5e-4);
}

}  // namespace
}  // namespace cmcl::eval
