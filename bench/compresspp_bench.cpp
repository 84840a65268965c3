#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

#include "cmcl/localization/kernel_thinning.hpp"
#include "cmcl/core/random.hpp"

namespace {

using cmcl::Rng;
using cmcl::localization::CompressPPConfig;
using cmcl::localization::CompressPPWorkspace;
using cmcl::localization::PointSet2;

// A particle-like cloud: a seeded mixture of 4 blobs (sigma 0.4 m) spread over a 10 m map, in
// the order a resampler leaves it (blob by blob).
PointSet2 particle_cloud(std::size_t n, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, "bench/particles");
  const double centres[4][2] = {{1.5, 2.0}, {7.0, 3.5}, {4.0, 8.0}, {8.5, 8.5}};
  PointSet2 points(static_cast<Eigen::Index>(n), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const auto c = static_cast<std::size_t>(4 * i / points.rows());
    points(i, 0) = rng.normal(centres[c][0], 0.4);
    points(i, 1) = rng.normal(centres[c][1], 0.4);
  }
  return points;
}

// CMCL's call: g = 3, lambda^2 = 1 m^2, delta = 0.5, 4 bins.
void run(benchmark::State& state, std::size_t n) {
  const PointSet2 points = particle_cloud(n, 1);
  CompressPPWorkspace workspace;
  const CompressPPConfig config;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto coreset = cmcl::localization::compresspp_kt(points, config, seed++, workspace);
    benchmark::DoNotOptimize(coreset.data());
  }
}

void BM_CompressPP_10000(benchmark::State& state) { run(state, 10000); }
void BM_CompressPP_2000(benchmark::State& state) { run(state, 2000); }

// The Gaussian kernel matrix of n points (Compress++ builds 16 of 256, 4 of 512 and one of 1024
// for 10000 points), reusing its buffer as Compress++ does.
void BM_GaussianKernelMatrix(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const PointSet2 points = particle_cloud(n, 2);
  cmcl::localization::KernelMatrix kernel;
  for (auto _ : state) {
    kernel.assign_gaussian(points, 1.0);
    benchmark::DoNotOptimize(kernel.row(0));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n * (n - 1) / 2));
}

}  // namespace

BENCHMARK(BM_CompressPP_10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompressPP_2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussianKernelMatrix)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
