#pragma once
// Point sets and helpers shared by the kernel-thinning tests (tests/localization/kernel_thinning*_test.cpp).

#include "cmcl/localization/kernel_thinning.hpp"
#include "cmcl/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <set>
#include <span>

namespace cmcl::localization::kernel_points {

inline UniformSource rng_source(Rng& rng) {
  return [&rng] { return rng.uniform01(); };
}

inline PointSet2 gaussian_points(std::size_t n, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, "test/gaussian");
  PointSet2 points(static_cast<Eigen::Index>(n), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    points(i, 0) = rng.normal();
    points(i, 1) = rng.normal();
  }
  return points;
}

// §6: 4 equal components, means 3 (+-1, +-1), unit variance.
inline PointSet2 mog_points(std::size_t n, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, "test/mog");
  PointSet2 points(static_cast<Eigen::Index>(n), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const std::uint64_t c = rng.uniform_index(4);
    points(i, 0) = ((c & 1) != 0 ? 3.0 : -3.0) + rng.normal();
    points(i, 1) = ((c & 2) != 0 ? 3.0 : -3.0) + rng.normal();
  }
  return points;
}

// MMD of an equal-weight coreset (positions of `kernel`) to the uniform measure on all positions.
inline double coreset_mmd(const KernelMatrix& kernel, const IndexList& coreset) {
  const std::span<const double> means = kernel.row_means();
  const double mean_k = std::accumulate(means.begin(), means.end(), 0.0) / static_cast<double>(means.size());
  return std::sqrt(std::max(0.0, relative_mmd2(kernel, coreset) + mean_k));
}

inline std::size_t distinct(const IndexList& list) { return std::set<std::size_t>(list.begin(), list.end()).size(); }

}  // namespace cmcl::localization::kernel_points
