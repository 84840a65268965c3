// Tests of kernel thinning and Compress++; the section marks (§6, §8 item 8, ...) refer to
// docs/compress-plus-plus.md, whose §8 lists the tested properties and where the golden vectors
// and the reference statistics come from.

#include "cmcl/localization/kernel_thinning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <set>
#include <span>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "cmcl/core/random.hpp"
#include "kernel_points.hpp"

namespace cmcl::localization {
namespace {

using namespace kernel_points;

// A fixed sequence of uniforms; counts the draws so tests can check the documented consumption.
struct Sequence {
  std::vector<double> values;
  std::size_t drawn = 0;

  UniformSource source() {
    return [this] {
      EXPECT_LT(drawn, values.size()) << "more uniforms drawn than supplied";
      return drawn < values.size() ? values[drawn++] : 0.5;
    };
  }
};

PointSet2 select_rows(const PointSet2& points, const IndexList& rows) {
  PointSet2 out(static_cast<Eigen::Index>(rows.size()), 2);
  for (std::size_t k = 0; k < rows.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = points.row(static_cast<Eigen::Index>(rows[k]));
  return out;
}

bool is_partition(IndexList a, const IndexList& b, const IndexList& whole) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  IndexList sorted_whole = whole;
  std::sort(sorted_whole.begin(), sorted_whole.end());
  return a == sorted_whole;
}

IndexList iota(std::size_t n) {
  IndexList list(n);
  std::iota(list.begin(), list.end(), std::size_t{0});
  return list;
}

// §8 item 8 golden points; kernel exp(-|x - y|^2 / 2), i.e. lambda^2 = 2.
PointSet2 golden_points() {
  PointSet2 points(16, 2);
  points << 0, 0, 1, .5, -.5, 1.2, 2, -1, .3, .3, -1.5, -.7, 1.1, 1.9, .8, -.2, -.9, .4, 2.4, .6, .1, -1.6, -2, 1, 1.6, -1.9, -.3, -.4, .6,
      2.3, -1.2, -1.8;
  return points;
}

const std::vector<double> kGoldenU = {.05, .95, .5, .25, .75, .1, .9, .6};

std::vector<double> golden_split_uniforms() {
  std::vector<double> u = kGoldenU;
  u.insert(u.end(), kGoldenU.rbegin(), kGoldenU.rend());
  return u;
}

double golden_mmd(const IndexList& coreset) {
  const PointSet2 points = golden_points();
  return mmd(select_rows(points, coreset), {}, points, {}, 2.0);
}

// ---------------------------------------------------------------------------------------------
// §8 items 1-7: structure.

TEST(KernelThinning, OutputLengthIsTwoToTheFloorLog4N) {
  const std::vector<std::pair<std::size_t, std::size_t>> cases = {
      {1, 1}, {3, 1}, {4, 2}, {15, 2}, {16, 4}, {17, 4}, {64, 8}, {100, 8}, {1000, 16}, {1024, 32}, {2000, 32}, {4096, 64}, {10000, 64}};
  CompressPPWorkspace workspace;
  for (const auto& [n, expected] : cases) {
    const PointSet2 points = gaussian_points(n, n);
    for (int g = 0; g <= 4; ++g) {
      const IndexList out = compresspp_kt(points, CompressPPConfig{.g = g}, 7, workspace);
      ASSERT_EQ(out.size(), expected) << "n = " << n << ", g = " << g;
      for (const std::size_t index : out) EXPECT_LT(index, n);
    }
  }
  EXPECT_TRUE(compresspp_kt(PointSet2(0, 2), CompressPPConfig{}, 7).empty());
}

TEST(KernelThinning, ABudgetGivesItsLargestPowerOfTwoThatTheFinalThinReaches) {
  // g = 3, 4 bins: the final thin halves m = 4 times from 2^4 sqrt(n'), so it reaches 1 ... 16 sqrt(n').
  const std::vector<std::tuple<std::size_t, int, std::size_t>> cases = {
      {10000, 64, 64}, {10000, 100, 64},  {10000, 128, 128}, {10000, 8, 8},   {10000, 1, 1}, {10000, 5000, 1024},
      {2000, 64, 64},  {2000, 4096, 512}, {2000, 3, 2},      {100, 1000, 64}, {100, 16, 16}, {3, 2, 1}};
  CompressPPWorkspace workspace;
  for (const auto& [n, budget, expected] : cases) {
    const IndexList out = compresspp_kt(gaussian_points(n, n), CompressPPConfig{.max_points = budget}, 7, workspace);
    EXPECT_EQ(out.size(), expected) << "n = " << n << ", budget = " << budget;
  }
  EXPECT_THROW(compresspp_kt(gaussian_points(16, 1), CompressPPConfig{.max_points = -1}, 1), std::invalid_argument);
  // A budget of sqrt(n') is Compress++ as published, draw for draw.
  const PointSet2 points = gaussian_points(4096, 5);
  EXPECT_EQ(compresspp_kt(points, CompressPPConfig{.max_points = 64}, 9, workspace),
            compresspp_kt(points, CompressPPConfig{}, 9, workspace));
}

TEST(KernelThinning, PowerOfFourPreThinning) {
  const IndexList kept = power_of_four_subsample(10000);
  ASSERT_EQ(kept.size(), 4096u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 9999u);
  for (std::size_t k = 1; k < kept.size(); ++k) EXPECT_LT(kept[k - 1], kept[k]);
  EXPECT_EQ(power_of_four_subsample(4096), iota(4096));
  EXPECT_EQ(power_of_four_subsample(3), IndexList{2});
  EXPECT_EQ(power_of_four_subsample(2000).size(), 1024u);
  // linspace(5, 0, 4) = 5, 3.33, 1.67, 0 -> 5, 3, 1, 0.
  EXPECT_EQ(power_of_four_subsample(6), (IndexList{0, 1, 3, 5}));
}

TEST(KernelThinning, InvalidConfigThrows) {
  const PointSet2 points = gaussian_points(64, 1);
  EXPECT_THROW(compresspp_kt(points, CompressPPConfig{.g = -1}, 1), std::invalid_argument);
  EXPECT_THROW(compresspp_kt(points, CompressPPConfig{.delta = 0.0}, 1), std::invalid_argument);
  EXPECT_THROW(compresspp_kt(points, CompressPPConfig{.lambda2 = -1.0}, 1), std::invalid_argument);
  EXPECT_THROW(compresspp_kt(points, CompressPPConfig{.num_bins = 2}, 1), std::invalid_argument);
  PointSet2 bad = points;
  bad(10, 1) = std::nan("");
  EXPECT_THROW(compresspp_kt(bad, CompressPPConfig{}, 1), std::invalid_argument);
}

TEST(KernelThinning, KernelHalvingPartitionsAndFirstPairIsAFairCoin) {
  const PointSet2 points = gaussian_points(64, 3);
  KernelMatrix kernel;
  kernel.assign_gaussian(points, 1.0);
  IndexList positions = iota(64);
  std::reverse(positions.begin(), positions.end());
  Rng rng(11);
  const KernelHalves halves = kernel_halving(kernel, positions, 0.5, rng_source(rng));
  EXPECT_EQ(halves.left.size(), 32u);
  EXPECT_EQ(halves.right.size(), 32u);
  EXPECT_TRUE(is_partition(halves.left, halves.right, positions));

  // alpha = 0 for the first pair, so P = 1/2: u <= P swaps (idx[1] goes to L).
  for (const auto& [u, expected] : {std::pair{0.4, positions[1]}, std::pair{0.6, positions[0]}}) {
    Sequence seq{std::vector<double>(32, 0.5)};
    seq.values[0] = u;
    const KernelHalves h = kernel_halving(kernel, positions, 0.5, seq.source());
    EXPECT_EQ(h.left[0], expected) << "u = " << u;
    EXPECT_EQ(seq.drawn, 32u);
  }
}

// §1a transcribed literally (alpha as the sum over earlier pairs), as an oracle.
KernelHalves reference_kernel_halving(const KernelMatrix& k, const IndexList& idx, double delta, const std::vector<double>& u) {
  KernelHalves out;
  double sigma2 = 0.0;
  const double log_m = 2.0 * std::log(2.0 * static_cast<double>(idx.size()) / delta);
  for (std::size_t i = 0; i < idx.size() / 2; ++i) {
    const std::size_t p = idx[2 * i];
    const std::size_t q = idx[2 * i + 1];
    const double b2 = k(p, p) + k(q, q) - 2.0 * k(p, q);
    double a = std::max(std::sqrt(sigma2 * b2 * log_m), b2);
    if (sigma2 == 0.0) {
      sigma2 = b2;
    } else if (a != 0.0) {
      sigma2 += b2 * std::max(0.0, 1.0 + (b2 - 2.0 * a) * sigma2 / (a * a));
    }
    if (a == 0.0) a = 1.0;
    double alpha = 0.0;
    for (std::size_t j = 0; j < i; ++j) {
      alpha += k(p, out.right[j]) - k(p, out.left[j]) + k(q, out.left[j]) - k(q, out.right[j]);
    }
    const bool swap = u[i] <= 0.5 * (1.0 - alpha / a);
    out.left.push_back(swap ? q : p);
    out.right.push_back(swap ? p : q);
  }
  return out;
}

TEST(KernelThinning, KernelHalvingMatchesTheLiteralAlgorithm) {
  const PointSet2 points = mog_points(200, 12);
  KernelMatrix kernel;
  kernel.assign_gaussian(points, 2.0);
  Rng rng(12);
  IndexList shuffled = iota(200);
  for (std::size_t i = 199; i > 0; --i) std::swap(shuffled[i], shuffled[rng.uniform_index(i + 1)]);
  IndexList offset(64);
  std::iota(offset.begin(), offset.end(), std::size_t{100});
  for (const IndexList& idx : {iota(200), offset, shuffled}) {
    for (const double delta : {0.5, 1e-6}) {
      Sequence seq{std::vector<double>(idx.size() / 2)};
      for (double& v : seq.values) v = rng.uniform01();
      const KernelHalves expected = reference_kernel_halving(kernel, idx, delta, seq.values);
      const KernelHalves halves = kernel_halving(kernel, idx, delta, seq.source());
      EXPECT_EQ(halves.left, expected.left);
      EXPECT_EQ(halves.right, expected.right);
    }
  }
}

TEST(KernelThinning, IdenticalPointsGiveNoNaN) {
  const PointSet2 points = PointSet2::Constant(16, 2, 0.25);
  KernelMatrix kernel;
  kernel.assign_gaussian(points, 1.0);
  Rng rng(5);
  const KernelHalves halves = kernel_halving(kernel, iota(16), 0.5, rng_source(rng));
  EXPECT_TRUE(is_partition(halves.left, halves.right, iota(16)));
  const IndexList thinned = kt_thin(kernel, 2, 0.5, rng_source(rng));
  EXPECT_FALSE(std::isnan(relative_mmd2(kernel, thinned)));
  EXPECT_EQ(coreset_mmd(kernel, thinned), 0.0);
  // goodpoints: 16 equal points, g = 0 -> [0, 0, 0, 0]; here the index is that of the first
  // bin's four-point halving, which depends on the stream.
  const IndexList out = compresspp_kt(points, CompressPPConfig{.g = 0}, 3);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_LT(out[0], 2u);
  for (const std::size_t index : out) EXPECT_EQ(index, out[0]);
}

TEST(KernelThinning, KtSplitGivesDisjointCandidatesCoveringAllPoints) {
  const PointSet2 points = mog_points(256, 4);
  KernelMatrix kernel;
  kernel.assign_gaussian(points, 8.0);
  for (int m = 0; m <= 4; ++m) {
    Sequence seq{std::vector<double>(static_cast<std::size_t>(m) * 128)};
    Rng rng(static_cast<std::uint64_t>(m));
    for (double& u : seq.values) u = rng.uniform01();
    const std::vector<IndexList> lists = kt_split(kernel, m, 0.5, seq.source());
    EXPECT_EQ(seq.drawn, static_cast<std::size_t>(m) * 128);
    ASSERT_EQ(lists.size(), std::size_t{1} << m);
    IndexList all;
    for (const IndexList& list : lists) {
      EXPECT_EQ(list.size(), 256u >> m);
      all.insert(all.end(), list.begin(), list.end());
    }
    EXPECT_TRUE(is_partition(all, {}, iota(256)));
  }
}

TEST(KernelThinning, RefineNeverIncreasesMmd) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const PointSet2 points = mog_points(128, seed);
    KernelMatrix kernel;
    kernel.assign_gaussian(points, 1.0 + static_cast<double>(seed));
    Rng rng(seed);
    const std::vector<IndexList> candidates = kt_split(kernel, 3, 0.5, rng_source(rng));
    const IndexList baseline = thinning_baseline(128, 16);
    IndexList best = kt_swap_best(kernel, candidates);
    const double mmd_baseline = coreset_mmd(kernel, baseline);
    const double mmd_best = coreset_mmd(kernel, best);
    for (const IndexList& candidate : candidates) EXPECT_LE(mmd_best, coreset_mmd(kernel, candidate) + 1e-12);
    EXPECT_LE(mmd_best, mmd_baseline + 1e-12);

    IndexList refined = best;
    kt_refine(kernel, refined);
    EXPECT_LE(coreset_mmd(kernel, refined), mmd_best + 1e-12);

    // Unique variant: C and N stay a partition of all positions.
    IndexList coreset = best;
    IndexList complement;
    const std::set<std::size_t> in_best(best.begin(), best.end());
    for (std::size_t y = 0; y < 128; ++y) {
      if (in_best.count(y) == 0) complement.push_back(y);
    }
    kt_refine_unique(kernel, coreset, complement);
    EXPECT_EQ(distinct(coreset), coreset.size());
    EXPECT_TRUE(is_partition(coreset, complement, iota(128)));
    EXPECT_LE(coreset_mmd(kernel, coreset), mmd_best + 1e-12);
    EXPECT_LE(coreset_mmd(kernel, refined), coreset_mmd(kernel, coreset) + 1e-12);
  }
}

TEST(KernelThinning, HalveAndCompressOutputsAreDistinct) {
  const PointSet2 points = mog_points(4096, 6);
  KernelMatrix kernel;
  const IndexList first = iota(256);
  kernel.assign_gaussian(points, first, 1.0);
  Rng rng(2);
  Sequence seq{std::vector<double>(129)};
  for (double& u : seq.values) u = rng.uniform01();
  const IndexList halved = symmetrized_halving(kernel, 1e-3, seq.source());
  EXPECT_EQ(seq.drawn, 129u);
  EXPECT_EQ(halved.size(), 128u);
  EXPECT_EQ(distinct(halved), 128u);

  // The compress stage of Compress++ (4 bins of 1024): 2^(g+1) sqrt(n') distinct points.
  for (int g = 0; g <= 4; ++g) {
    IndexList merged;
    for (std::size_t b = 0; b < 4; ++b) {
      IndexList bin(1024);
      std::iota(bin.begin(), bin.end(), b * 1024);
      const IndexList part = compress(points, bin, g, 1e-7, 1.0, rng_source(rng), kernel);
      EXPECT_EQ(part.size(), (std::size_t{1} << g) * 32u);
      for (const std::size_t index : part) EXPECT_EQ(index / 1024, b);
      merged.insert(merged.end(), part.begin(), part.end());
    }
    EXPECT_EQ(merged.size(), (std::size_t{2} << g) * 64u) << "g = " << g;
    EXPECT_EQ(distinct(merged), merged.size()) << "g = " << g;
  }
}

TEST(KernelThinning, SameSeedSameOutput) {
  const PointSet2 points = mog_points(10000, 8);
  CompressPPWorkspace workspace;
  const IndexList a = compresspp_kt(points, CompressPPConfig{}, 42, workspace);
  const IndexList b = compresspp_kt(points, CompressPPConfig{}, 42, workspace);
  const IndexList c = compresspp_kt(points, CompressPPConfig{}, 42);
  const IndexList d = compresspp_kt(points, CompressPPConfig{}, 43, workspace);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_NE(a, d);
}

TEST(KernelThinning, ScalingTheKernelDoesNotChangeTheOutput) {
  const PointSet2 points = mog_points(256, 9);
  KernelMatrix kernel;
  kernel.assign_gaussian(points, 2.0);
  Eigen::MatrixXd values(256, 256);
  for (Eigen::Index i = 0; i < 256; ++i) {
    for (Eigen::Index j = 0; j < 256; ++j) values(i, j) = kernel(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  }
  Rng rng(4);
  std::vector<double> u(4 * 128 + 1);
  for (double& v : u) v = rng.uniform01();
  for (const double scale : {2.5, 0.3}) {
    KernelMatrix scaled;
    scaled.assign(values * scale);
    Sequence s1{u};
    Sequence s2{u};
    EXPECT_EQ(kt_thin(kernel, 4, 0.5, s1.source()), kt_thin(scaled, 4, 0.5, s2.source())) << scale;
    Sequence s3{u};
    Sequence s4{u};
    EXPECT_EQ(symmetrized_halving(kernel, 1e-3, s3.source()), symmetrized_halving(scaled, 1e-3, s4.source())) << scale;
  }
}

TEST(KernelThinning, KernelMatrixAgainstBruteForce) {
  // 40 (one block and a part), 128 (padded rows), 130 points; lambda^2 = 0.05 takes the clamped
  // path (far pairs below exp(-708) are 0).
  for (const auto& [n, lambda2] : {std::pair{40u, 1.7}, std::pair{128u, 1.7}, std::pair{130u, 1.7}, std::pair{100u, 0.05}}) {
    const PointSet2 p = mog_points(n, n);
    IndexList rows = iota(n);
    std::reverse(rows.begin(), rows.end());
    rows[3] = rows[5];  // a repeated row
    KernelMatrix kernel;
    kernel.assign_gaussian(p, rows, lambda2);
    ASSERT_EQ(kernel.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::RowVector2d pi = p.row(static_cast<Eigen::Index>(rows[i]));
      double row_sum = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        const Eigen::RowVector2d pj = p.row(static_cast<Eigen::Index>(rows[j]));
        const double exponent = (pi - pj).squaredNorm() / lambda2;
        const double expected = std::exp(-exponent);
        // Relative error of exp from the rounding of its argument: about exponent * 2^-53.
        EXPECT_NEAR(kernel(i, j), expected, 1e-15 * (1.0 + exponent) * expected + 1e-300) << i << ", " << j;
        EXPECT_EQ(kernel(i, j), kernel(j, i));
        row_sum += kernel(i, j);
      }
      EXPECT_NEAR(kernel.row_means()[i], row_sum / static_cast<double>(n), 1e-15);
    }
    EXPECT_EQ(kernel(3, 5), 1.0);
  }
  // Far apart points: the kernel underflows to exactly 0.
  PointSet2 far(2, 2);
  far << 0, 0, 1e3, 0;
  KernelMatrix kernel;
  kernel.assign_gaussian(far, 1.0);
  EXPECT_EQ(kernel(0, 1), 0.0);
  EXPECT_EQ(kernel(1, 1), 1.0);
}

TEST(KernelThinning, MmdAgainstBruteForce) {
  const PointSet2 p = mog_points(40, 10);
  const PointSet2 q = gaussian_points(30, 10);
  std::vector<double> wp(40);
  std::vector<double> wq(30);
  Rng rng(1);
  for (double& w : wp) w = rng.uniform01();
  for (double& w : wq) w = rng.uniform01();
  auto k = [](const auto& a, const auto& b) { return std::exp(-(a - b).squaredNorm() / 1.7); };
  auto inner = [&](const PointSet2& a, const std::vector<double>& wa, const PointSet2& b, const std::vector<double>& wb) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      for (Eigen::Index j = 0; j < b.rows(); ++j)
        sum += wa[static_cast<std::size_t>(i)] * wb[static_cast<std::size_t>(j)] * k(a.row(i), b.row(j));
    }
    return sum;
  };
  const double pq = inner(p, wp, q, wq);
  EXPECT_NEAR(gaussian_kernel_mean(p, wp, q, wq, 1.7), pq, 1e-12);
  EXPECT_NEAR(mmd(p, wp, q, wq, 1.7), std::sqrt(inner(p, wp, p, wp) + inner(q, wq, q, wq) - 2.0 * pq), 1e-12);
  // Empty weights are uniform.
  const std::vector<double> up(40, 1.0 / 40.0);
  const std::vector<double> uq(30, 1.0 / 30.0);
  EXPECT_NEAR(mmd(p, {}, q, {}, 1.7), mmd(p, up, q, uq, 1.7), 1e-12);
  // Equal sets: MMD^2 rounds to about +-1e-16 and is clamped, never NaN.
  EXPECT_LT(mmd(p, {}, p, {}, 1.7), 1e-7);
}

// ---------------------------------------------------------------------------------------------
// §8 item 8: golden vectors from goodpoints' ktc.

TEST(KernelThinning, GoldenKernelEntry) {
  KernelMatrix kernel;
  kernel.assign_gaussian(golden_points(), 2.0);
  EXPECT_NEAR(kernel(0, 1), 0.535261428519, 1e-12);
  EXPECT_EQ(kernel(0, 1), kernel(1, 0));
}

TEST(KernelThinning, GoldenKernelHalving) {
  KernelMatrix kernel;
  kernel.assign_gaussian(golden_points(), 2.0);
  Sequence seq{kGoldenU};
  const KernelHalves halves = kernel_halving(kernel, iota(16), 0.5, seq.source());
  EXPECT_EQ(halves.left, (IndexList{1, 2, 5, 7, 8, 11, 12, 14}));
  EXPECT_EQ(halves.right, (IndexList{0, 3, 4, 6, 9, 10, 13, 15}));
  EXPECT_EQ(seq.drawn, 8u);
}

TEST(KernelThinning, GoldenKtSplitBestRefine) {
  KernelMatrix kernel;
  kernel.assign_gaussian(golden_points(), 2.0);
  Sequence seq{golden_split_uniforms()};
  const std::vector<IndexList> candidates = kt_split(kernel, 2, 0.5, seq.source());
  EXPECT_EQ(seq.drawn, 16u);
  ASSERT_EQ(candidates.size(), 4u);
  EXPECT_EQ(candidates[0], (IndexList{1, 5, 11, 12}));
  EXPECT_EQ(candidates[1], (IndexList{2, 7, 8, 14}));
  EXPECT_EQ(candidates[2], (IndexList{3, 4, 9, 15}));
  EXPECT_EQ(candidates[3], (IndexList{0, 6, 10, 13}));

  const IndexList baseline = thinning_baseline(16, 4);
  EXPECT_EQ(baseline, (IndexList{3, 7, 11, 15}));
  const IndexList best = kt_swap_best(kernel, candidates);
  EXPECT_EQ(best, (IndexList{1, 5, 11, 12}));

  IndexList refined = best;
  kt_refine(kernel, refined);
  EXPECT_EQ(refined, (IndexList{4, 13, 6, 3}));
  IndexList unique = best;
  IndexList complement = {0, 2, 3, 4, 6, 7, 8, 9, 10, 13, 14, 15};
  kt_refine_unique(kernel, unique, complement);
  EXPECT_EQ(unique, (IndexList{4, 13, 6, 3}));

  Sequence again{golden_split_uniforms()};
  EXPECT_EQ(kt_thin(kernel, 2, 0.5, again.source()), (IndexList{4, 13, 6, 3}));

  // MMD to the 16 points, through mmd() and through the kernel matrix.
  EXPECT_NEAR(golden_mmd(baseline), 0.372210, 1e-6);
  const std::vector<double> expected = {0.347938, 0.362626, 0.360030, 0.371148};
  for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(golden_mmd(candidates[c]), expected[c], 1e-6) << c;
  EXPECT_NEAR(golden_mmd(refined), 0.273508, 1e-6);
  EXPECT_NEAR(coreset_mmd(kernel, refined), 0.273508, 1e-6);
  EXPECT_NEAR(coreset_mmd(kernel, baseline), 0.372210, 1e-6);
}

TEST(KernelThinning, GoldenFourPointHalving) {
  const PointSet2 points = golden_points().topRows(4);
  KernelMatrix kernel;
  kernel.assign_gaussian(points, 2.0);
  Sequence low{{0.3}};
  EXPECT_EQ(four_point_halving(kernel, low.source()), (IndexList{0, 3}));
  Sequence high{{0.7}};
  EXPECT_EQ(four_point_halving(kernel, high.source()), (IndexList{1, 2}));
  Sequence through_halve{{0.3}};
  EXPECT_EQ(symmetrized_halving(kernel, 0.5, through_halve.source()), (IndexList{0, 3}));
  EXPECT_EQ(through_halve.drawn, 1u);
}

}  // namespace
}  // namespace cmcl::localization
