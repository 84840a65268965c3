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

TEST(McNemar, ExactTwoSidedBinomialTails) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 6), 2.0 / 64.0);             // 2 P(X <= 0), X ~ B(6, 1/2)
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);  // (1 + 10) / 2^10, twice
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(9, 1), mcnemar_exact_p(1, 9));
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(5, 5), 1.0);  // capped at 1
  EXPECT_LT(mcnemar_exact_p(100, 160), 0.001);   // large n stays finite
}

TEST(Holm, StepDownAdjustment) {
  const std::vector<double> p{0.01, 0.04, 0.03, 0.5};
  const auto adjusted = holm_adjust(p);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.04);  // 4 x 0.01
  EXPECT_DOUBLE_EQ(adjusted[2], 0.09);  // 3 x 0.03
  EXPECT_DOUBLE_EQ(adjusted[1], 0.09);  // max(2 x 0.04, 0.09): monotone
  EXPECT_DOUBLE_EQ(adjusted[3], 0.5);
}

TEST(Bootstrap, SeededIntervalAroundTheMean) {
  std::vector<int> d(100, 0);
  for (int i = 0; i < 30; ++i) d[static_cast<std::size_t>(i)] = 1;
  for (int i = 30; i < 40; ++i) d[static_cast<std::size_t>(i)] = -1;  // mean 0.2
  const Interval a = bootstrap_mean_interval(d, 7), b = bootstrap_mean_interval(d, 7);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 0.2);
  EXPECT_GT(a.hi, 0.2);
  // Close to the normal interval 0.2 +- 1.96 sd / sqrt(n), sd^2 = 0.4 - 0.04.
  EXPECT_NEAR(a.hi - a.lo, 2.0 * 1.96 * std::sqrt(0.36 / 100.0), 0.03);
}

}  // namespace
}  // namespace cmcl::eval
