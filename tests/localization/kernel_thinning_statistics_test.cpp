// Statistics of Compress++ over seeds (docs/compress-plus-plus.md, §8 items 9-13): what its
// coresets keep of the input against i.i.d. samples, by g and kernel.

#include "cmcl/localization/kernel_thinning.hpp"
#include "cmcl/core/random.hpp"
#include "kernel_points.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

namespace cmcl::localization {
namespace {

using namespace kernel_points;

// ---------------------------------------------------------------------------------------------
// §8 items 9-13: statistics over seeds 0 ... 19, n = 4096 i.i.d. points, 64-point coresets, MMD
// to the input set (MMD_in of §6). Each scenario is measured once and shared by
// the tests that read it; all three take about 4 s in Release.

constexpr std::uint64_t kSeeds = 20;
constexpr std::size_t kN = 4096;

struct Scenario {
  bool mog = true;
  double lambda2 = 8.0;
  bool with_g0 = false;
  bool with_g4_and_kt = false;
};

struct Measured {
  double iid = 0.0;  // means over seeds
  double g0 = 0.0;
  double g3 = 0.0;
  double g4 = 0.0;
  double kt = 0.0;
  double distinct_g0 = 0.0;
  double distinct_g3 = 0.0;
};

Measured measure(const Scenario& scenario) {
  Measured sum;
  KernelMatrix kernel;
  CompressPPWorkspace workspace;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const PointSet2 points = scenario.mog ? mog_points(kN, seed) : gaussian_points(kN, seed);
    kernel.assign_gaussian(points, scenario.lambda2);
    // The i.i.d. baseline: 64 input points drawn with replacement (64 i.i.d. draws from P).
    Rng iid_rng = Rng::stream(seed, "test/iid");
    IndexList iid(64);
    for (std::size_t& index : iid) index = iid_rng.uniform_index(kN);
    sum.iid += coreset_mmd(kernel, iid);
    const IndexList g3 = compresspp_kt(points, CompressPPConfig{.g = 3, .lambda2 = scenario.lambda2}, seed, workspace);
    sum.g3 += coreset_mmd(kernel, g3);
    sum.distinct_g3 += static_cast<double>(distinct(g3));
    if (scenario.with_g0) {
      const IndexList g0 = compresspp_kt(points, CompressPPConfig{.g = 0, .lambda2 = scenario.lambda2}, seed, workspace);
      sum.g0 += coreset_mmd(kernel, g0);
      sum.distinct_g0 += static_cast<double>(distinct(g0));
    }
    if (scenario.with_g4_and_kt) {
      const IndexList g4 = compresspp_kt(points, CompressPPConfig{.g = 4, .lambda2 = scenario.lambda2}, seed, workspace);
      sum.g4 += coreset_mmd(kernel, g4);
      Rng kt_rng = Rng::stream(seed, "test/kt");
      sum.kt += coreset_mmd(kernel, kt_thin(kernel, 6, 0.5, rng_source(kt_rng)));
    }
  }
  const double count = static_cast<double>(kSeeds);
  for (double* value : {&sum.iid, &sum.g0, &sum.g3, &sum.g4, &sum.kt, &sum.distinct_g0, &sum.distinct_g3}) {
    *value /= count;
  }
  std::printf("[ measured ] %s, lambda2 = %g, mean over %d seeds: MMD_in iid %.4f, g3 %.4f, distinct g3 %.1f",
              scenario.mog ? "MoG" : "N(0, I)", scenario.lambda2, static_cast<int>(kSeeds), sum.iid, sum.g3, sum.distinct_g3);
  if (scenario.with_g0) std::printf(", g0 %.4f, distinct g0 %.1f", sum.g0, sum.distinct_g0);
  if (scenario.with_g4_and_kt) std::printf(", g4 %.4f, full KT %.4f", sum.g4, sum.kt);
  std::printf("\n");
  return sum;
}

const Measured& mog_wide() {
  static const Measured measured = measure({.mog = true, .lambda2 = 8.0, .with_g0 = true, .with_g4_and_kt = true});
  return measured;
}

const Measured& gaussian_wide() {
  static const Measured measured = measure({.mog = false, .lambda2 = 8.0, .with_g0 = false, .with_g4_and_kt = true});
  return measured;
}

const Measured& mog_cmcl() {
  static const Measured measured = measure({.mog = true, .lambda2 = 1.0});
  return measured;
}

// Item 9 (reference, §8: g3 0.0112, iid/g3 9.9).
TEST(KernelThinningStatistics, MogWideKernelIsFarBetterThanIid) {
  const Measured& m = mog_wide();
  EXPECT_LE(m.g3, 0.016);
  EXPECT_GE(m.iid / m.g3, 5.0);
}

// Item 10 (reference, §8: ratios 13 and 3.4).
TEST(KernelThinningStatistics, GaussianAndCmclKernelBeatIid) {
  const Measured& gaussian = gaussian_wide();
  EXPECT_GE(gaussian.iid / gaussian.g3, 6.0);
  const Measured& cmcl = mog_cmcl();
  EXPECT_GE(cmcl.iid / cmcl.g3, 2.5);
}

// Item 11 (reference, §8: 0.0112 vs 0.0318).
TEST(KernelThinningStatistics, LargerGIsBetterOnAverage) {
  const Measured& m = mog_wide();
  EXPECT_LT(m.g3, m.g0);
}

// Item 12 (reference, §8: g4 within 1.4 % (MoG) and 2 % (Gaussian) of full KT).
TEST(KernelThinningStatistics, G4IsWithinFifteenPercentOfFullKt) {
  for (const Measured* m : {&mog_wide(), &gaussian_wide()}) {
    EXPECT_LE(m->g4, 1.15 * m->kt);
    EXPECT_LT(m->kt, m->g0 > 0.0 ? m->g0 : m->iid);
  }
}

// Item 13 (reference, §8: 62.8 and 63.5 distinct of 64 at g = 3, 55 at g = 0).
TEST(KernelThinningStatistics, FinalStageDuplicatesAreRare) {
  EXPECT_GE(mog_wide().distinct_g3, 60.0);
  EXPECT_GE(mog_cmcl().distinct_g3, 60.0);
  EXPECT_LT(mog_wide().distinct_g0, 64.0);
}

}  // namespace
}  // namespace cmcl::localization
