// The beam-end model on end points and particles far off the map: huge, infinite and NaN
// coordinates count as off-map beams, with no integer overflow (fuzz/README.md, sanitizers);
// every vector version of its inner sum equals the portable one.

#include "cmcl/localization/beam_end_model.hpp"
#include "cmcl/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace cmcl::localization {
namespace {

/// A 4 x 2 m map of 0.1 m cells, everything 0.3 m from an obstacle.
LocalizationMap flat_map() {
  const GridGeometry g{40, 20, 0.1, {0.0, 0.0}};
  return LocalizationMap(g, std::vector<float>(800, 0.3f), std::vector<std::uint8_t>(800, 1));
}

/// log factor when every beam ends off the map: -clip^2 / (2 sigma^2), sigma 0.5, clip 2.
constexpr double kAllOffMap = -4.0 / (2 * 0.25);

TEST(BeamEndModel, EndPointsFarOffTheMapCountAsOffMap) {
  const LocalizationMap map = flat_map();
  const BeamEndModel model(map, {});
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float huge = std::numeric_limits<float>::max();
  // Beyond the int range, infinite, NaN, and rows whose index row * width exceeds the int range.
  const BeamEndModel::Endpoints ends{{1e30f, -1e30f, inf, -inf, nan, huge, 0.0f, 0.0f, -huge},
                                     {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, huge, 1e7f, -1e7f, nan}};
  for (const double theta : {0.0, 0.7, std::numbers::pi}) {
    EXPECT_NEAR(model.log_factor({1.05, 1.05, theta}, ends), kAllOffMap, 1e-9) << theta;
  }
  // One beam on the map keeps its own distance beside them.
  BeamEndModel::Endpoints mixed = ends;
  mixed.x.push_back(0.5f);
  mixed.y.push_back(0.0f);
  const double n = static_cast<double>(mixed.size());
  EXPECT_NEAR(model.log_factor({1.05, 1.05, 0.0}, mixed), ((n - 1) * kAllOffMap - 0.09 / (2 * 0.25)) / n, 1e-9);
}

TEST(BeamEndModel, ParticlesFarOffTheMapSeeEveryBeamOffMap) {
  const LocalizationMap map = flat_map();
  const BeamEndModel model(map, {});
  const BeamEndModel::Endpoints ends{{1.0f, 0.5f, -0.5f}, {0.0f, 0.5f, 0.0f}};
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Pose2 poses[] = {{1e300, 1.0, 0.0}, {1.0, -1e300, 0.0}, {1e9, 1e9, 0.3}, {inf, 1.0, 0.0}, {nan, 1.0, 0.0}, {1.0, nan, 0.0}};
  ParticleSet particles(std::size(poses));
  for (std::size_t i = 0; i < std::size(poses); ++i) {
    particles.set(i, poses[i]);
    particles.weight[i] = 1.0;
  }
  model.weigh(particles, ends, 0, particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) EXPECT_NEAR(std::log(particles.weight[i]), kAllOffMap, 1e-9) << i;
  // A NaN heading turns every end point into NaN: off the map as well.
  EXPECT_NEAR(model.log_factor({1.05, 1.05, nan}, ends), kAllOffMap, 1e-9);
}

TEST(BeamEndModel, HugeAndNonFiniteRangesInAScanGiveOffMapEndPoints) {
  const LocalizationMap map = flat_map();
  const BeamEndModel model(map, {});
  const float huge = std::numeric_limits<float>::max();
  const std::vector<float> ranges{huge, 1e20f, 0.5f};
  const std::vector<std::uint8_t> valid{1, 1, 1};
  // range_max infinite keeps the huge ranges; a NaN angle makes every end point NaN.
  const RangeScan wide{0.0, 0.3, std::numeric_limits<double>::infinity(), ranges, valid};
  const auto ends = model.endpoints(wide);
  ASSERT_EQ(ends.size(), 3u);
  const double n = 3.0;
  EXPECT_NEAR(model.log_factor({1.05, 1.05, 0.0}, ends), (2 * kAllOffMap - 0.09 / (2 * 0.25)) / n, 1e-9);
  const RangeScan nan_angles{std::numeric_limits<double>::quiet_NaN(), 0.3, 12.0, ranges, valid};
  const auto nan_ends = model.endpoints(nan_angles);
  ASSERT_EQ(nan_ends.size(), 1u);
  EXPECT_NEAR(model.log_factor({1.05, 1.05, 0.0}, nan_ends), kAllOffMap, 1e-9);
}

TEST(BeamEndModel, RobustFormIsTheGeometricMeanOfGaussianAndUniformMixtures) {
  const LocalizationMap map = flat_map();
  BeamEndModelConfig config;
  config.z_rand = 0.05;
  const BeamEndModel model(map, config);
  const auto mixture = [](double d) { return 0.95 * std::exp(-d * d / 0.5) + 0.05; };
  // Two beams on the map (0.3 m from an obstacle), one off it (the 2 m clip).
  const BeamEndModel::Endpoints ends{{0.5f, -0.5f, 100.0f}, {0.0f, 0.0f, 0.0f}};
  const double expected = (2 * std::log(mixture(0.3)) + std::log(mixture(2.0))) / 3;
  EXPECT_NEAR(model.log_factor({1.05, 1.05, 0.0}, ends), expected, 1e-4);  // quantized in 1e-4 per beam
  // An outlier costs the robust model at most -log(z_rand) per beam, the Gaussian 8 (2 m clip).
  EXPECT_LT(-model.log_factor({1.05, 1.05, 0.0}, {{100.0f}, {0.0f}}), -std::log(0.05) + 1e-3);
  EXPECT_NEAR(BeamEndModel(map, {}).log_factor({1.05, 1.05, 0.0}, {{100.0f}, {0.0f}}), -8.0, 1e-9);
  EXPECT_THROW(BeamEndModel(map, {0.5, 2.0, 1, 0.001}), std::invalid_argument);
  EXPECT_THROW(BeamEndModel(map, {0.5, 2.0, 1, 1.0}), std::invalid_argument);
}

TEST(BeamEndModel, ClipsBeyondTwoAndAHalfMetresTakeACoarserUnit) {
  const LocalizationMap map = flat_map();
  EXPECT_NO_THROW(BeamEndModel(map, {0.5, BeamEndModel::kMaxDistance_m, 1}));
  EXPECT_THROW(BeamEndModel(map, {0.5, 25.1, 1}), std::invalid_argument);
  EXPECT_EQ(BeamEndModel::squared_distance_unit_m2(2.0), BeamEndModel::kSquaredDistanceUnit_m2);
  EXPECT_EQ(BeamEndModel::squared_distance_unit_m2(20.0), 400.0 / 65535.0);
  // The original's clip of 20 m: an off-map beam costs (20 / sigma)^2 / 2 exactly, as 20^2 is a
  // whole number of units.
  EXPECT_NEAR(BeamEndModel(map, {5.0, 20.0, 1}).log_factor({1.05, 1.05, 0.0}, {{100.0f}, {0.0f}}), -400.0 / (2 * 25.0), 1e-9);
}

/// Every version this CPU runs gives the portable version's sum: particles on, beside and far off
/// a 37 x 23 field of random values (odd sizes, so rows do not align), end point counts around
/// the vector widths, and non-finite coordinates.
TEST(BeamEndModel, EveryKernelVersionGivesThePortableSum) {
  const auto kernels = supported_beam_sum_kernels();
  ASSERT_EQ(std::string(kernels.front().name), "portable");
  Rng rng(21);
  const int width = 37, height = 23;
  std::vector<std::uint16_t> field(static_cast<std::size_t>(width * height) + 1, 0);
  for (std::size_t i = 0; i + 1 < field.size(); ++i) field[i] = static_cast<std::uint16_t>(rng.uniform(0.0, 40000.0));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (const std::size_t beams : {1u, 7u, 8u, 9u, 15u, 16u, 17u, 33u, 667u}) {
    std::vector<float> ex(beams), ey(beams);
    for (std::size_t b = 0; b < beams; ++b) {
      ex[b] = static_cast<float>(rng.uniform(-3.0, 3.0));
      ey[b] = static_cast<float>(rng.uniform(-3.0, 3.0));
    }
    if (beams > 8) ex[3] = nan, ey[5] = inf, ex[7] = -1e30f;
    const BeamSumInput in{ex.data(), ey.data(), beams, field.data(), width, height, 40000};
    for (int trial = 0; trial < 200; ++trial) {
      const auto px = static_cast<float>(rng.uniform(-10.0, 47.0)), py = static_cast<float>(rng.uniform(-10.0, 33.0));
      const double theta = rng.uniform(-4.0, 4.0);
      const auto cr = static_cast<float>(10.0 * std::cos(theta)), sr = static_cast<float>(10.0 * std::sin(theta));
      const std::uint32_t expected = kernels.front().sum(in, px, py, cr, sr);
      for (const auto& kernel : kernels) EXPECT_EQ(kernel.sum(in, px, py, cr, sr), expected) << kernel.name << " " << beams << " " << trial;
    }
  }
}

}  // namespace
}  // namespace cmcl::localization
