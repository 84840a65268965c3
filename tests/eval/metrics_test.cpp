#include "cmcl/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace cmcl::eval {
namespace {

/// 0 .. 100 s at 10 Hz; the estimate is off by `error_m(t)` metres along x, heading exact.
std::vector<Sample> run(const std::function<double(double)>& error_m) {
  std::vector<Sample> s;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.1 * k;
    s.push_back({t, {1.0, 2.0, 0.5}, {1.0 + error_m(t), 2.0, 0.5}});
  }
  return s;
}

TEST(Metrics, ConvergesAtTenSeconds) {
  const auto m = compute_metrics(run([](double t) { return t < 10.0 - 1e-9 ? 1.0 : 0.1; }), 0.0);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_NEAR(*m.convergence_s, 10.0, 1e-9);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(*m.ate_position_m, 0.1, 1e-12);
  EXPECT_NEAR(*m.ate_heading_rad, 0.0, 1e-12);
}

TEST(Metrics, ConvergenceTimeIsCountedFromT0) {
  const auto m = compute_metrics(run([](double t) { return t < 30.0 - 1e-9 ? 1.0 : 0.0; }), 12.5);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_NEAR(*m.convergence_s, 17.5, 1e-9);
  // Samples before t0 never count, even within the threshold.
  const auto early = compute_metrics(run([](double t) { return t < 5.0 || t >= 30.0 - 1e-9 ? 0.0 : 1.0; }), 12.5);
  EXPECT_NEAR(*early.convergence_s, 17.5, 1e-9);
}

TEST(Metrics, DivergingFourPercentOfTheRemainingTimeIsTolerated) {
  // Converged at 10 s: 90 s remain, 5 % of it is 4.5 s. Out for 3.6 s (4 %).
  const auto m = compute_metrics(run([](double t) { return t < 10.0 - 1e-9 || (t >= 50.0 - 1e-9 && t < 53.6 - 1e-9) ? 1.0 : 0.0; }), 0.0);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_NEAR(*m.convergence_s, 10.0, 1e-9);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(*m.ate_position_m, std::sqrt(36.0 / 901.0), 1e-9);  // 36 of the 901 samples from 10 s are 1 m off
}

TEST(Metrics, DivergingSixPercentMovesConvergenceAfterTheDivergence) {
  // Out for 5.4 s (6 % of 90 s): 10 s no longer qualifies; the first time that does is 55.4 s.
  const auto m = compute_metrics(run([](double t) { return t < 10.0 - 1e-9 || (t >= 50.0 - 1e-9 && t < 55.4 - 1e-9) ? 1.0 : 0.0; }), 0.0);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_GT(*m.convergence_s, 10.0);
  EXPECT_NEAR(*m.convergence_s, 55.4, 1e-9);
  EXPECT_TRUE(m.success);  // 55.4 s is within the first 90 %
  EXPECT_NEAR(*m.ate_position_m, 0.0, 1e-12);
}

TEST(Metrics, ConvergingOnlyAfterNinetyPercentIsAFailure) {
  const auto m = compute_metrics(run([](double t) { return t < 95.0 - 1e-9 ? 1.0 : 0.0; }), 0.0);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_NEAR(*m.convergence_s, 95.0, 1e-9);
  EXPECT_FALSE(m.success);
  const auto edge = compute_metrics(run([](double t) { return t < 90.0 - 1e-9 ? 1.0 : 0.0; }), 0.0);
  EXPECT_TRUE(edge.success);  // exactly at 90 %
}

TEST(Metrics, NeverConverging) {
  const auto m = compute_metrics(run([](double) { return 0.31; }), 0.0);
  EXPECT_FALSE(m.convergence_s);
  EXPECT_FALSE(m.success);
  EXPECT_FALSE(m.ate_position_m);
  EXPECT_NEAR(m.mean_position_error_m, 0.31, 1e-12);
  EXPECT_NEAR(m.final_position_error_m, 0.31, 1e-12);
}

TEST(Metrics, HeadingErrorAcrossPlusMinusPi) {
  const Sample s{0.0, {0, 0, std::numbers::pi - 0.05}, {0, 0, -std::numbers::pi + 0.05}};
  EXPECT_NEAR(heading_error(s), 0.1, 1e-12);
  EXPECT_TRUE(within(s, {}));
  const Sample off{0.0, {0, 0, 0.2}, {0, 0, -0.15}};
  EXPECT_FALSE(within(off, {}));
}

TEST(Metrics, ConvergenceCurveIsTheFractionWithinAtEachDelay) {
  const auto a = run([](double t) { return t < 10.0 - 1e-9 ? 1.0 : 0.0; });
  const auto b = run([](double t) { return t < 40.0 - 1e-9 ? 1.0 : 0.0; });
  const auto curve = convergence_curve({a, b}, {0.0, 20.0}, {0.0, 15.0, 25.0, 200.0});
  EXPECT_DOUBLE_EQ(curve[0], 0.0);
  EXPECT_DOUBLE_EQ(curve[1], 0.5);  // a at 15 s, b at 35 s
  EXPECT_DOUBLE_EQ(curve[2], 1.0);
  EXPECT_DOUBLE_EQ(curve[3], 1.0);  // past their ends: their last samples
}

}  // namespace
}  // namespace cmcl::eval
