// World benchmarks (docs/benchmarks.md): map load + distance field, A* across Env2, Box2D LiDAR rays.

#include "cmcl/core/random.hpp"
#include "cmcl/world/box2d_geometry.hpp"
#include "cmcl/world/distance_field.hpp"
#include "cmcl/world/map.hpp"
#include "cmcl/world/planner.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

const std::string kEnv2 = std::string(CMCL_SOURCE_DIR) + "/world/maps/env2.yaml";

void BM_Env2LoadAndDistanceField(benchmark::State& state) {
  for (auto _ : state) {
    const auto map = cmcl::world::load_map(kEnv2);
    const auto field = cmcl::world::compute_distance_field(map.grid);
    benchmark::DoNotOptimize(field.distance_m.data());
  }
}
BENCHMARK(BM_Env2LoadAndDistanceField)->Unit(benchmark::kMillisecond);

void BM_Env2DistanceFieldOnly(benchmark::State& state) {
  const auto map = cmcl::world::load_map(kEnv2);
  for (auto _ : state) {
    const auto field = cmcl::world::compute_distance_field(map.grid);
    benchmark::DoNotOptimize(field.distance_m.data());
  }
}
BENCHMARK(BM_Env2DistanceFieldOnly)->Unit(benchmark::kMillisecond);

/// The two passable cells farthest apart along x, so the path crosses the whole map.
std::pair<Eigen::Vector2d, Eigen::Vector2d> far_apart(const cmcl::world::Traversability& space) {
  const auto& cells = space.passable_cells();
  const auto& g = space.grid();
  std::size_t a = cells.front(), b = cells.front();
  for (std::size_t i : cells) {
    const auto c = g.cell_of_index(i);
    if (space.region(c) != space.region(g.cell_of_index(cells.front()))) continue;
    if (c.col + c.row < g.cell_of_index(a).col + g.cell_of_index(a).row) a = i;
    if (c.col - c.row > g.cell_of_index(b).col - g.cell_of_index(b).row) b = i;
  }
  return {g.center_of(g.cell_of_index(a)), g.center_of(g.cell_of_index(b))};
}

void BM_Env2AStarAcross(benchmark::State& state) {
  const auto map = cmcl::world::load_map(kEnv2);
  const cmcl::world::Traversability space(map.grid, 0.2);
  const auto [from, to] = far_apart(space);
  double length = 0.0;
  for (auto _ : state) {
    const auto path = cmcl::world::plan_path(space, from, to);
    length = path ? path->length_m : -1.0;
    benchmark::DoNotOptimize(length);
  }
  state.counters["path_m"] = length;
}
BENCHMARK(BM_Env2AStarAcross)->Unit(benchmark::kMillisecond);

/// A full LiDAR scan, 667 beams of 12 m, from random free poses in Env2 (vector world geometry):
/// arg 0 through b2World::RayCast (Box2D's broad-phase tree), arg 1 through world::RayCaster
/// (the walls in a static tree of their own, rebuilt bottom-up), as the simulator casts.
void BM_Env2Box2DScan667(benchmark::State& state) {
  const auto map = cmcl::world::load_map(kEnv2);
  b2World world(b2Vec2(0.0f, 0.0f));
  cmcl::world::add_static_geometry(world, map);
  const cmcl::world::RayCaster rays(world);
  const bool static_tree = state.range(0) == 1;
  const cmcl::world::Traversability space(map.grid, 0.2);
  cmcl::Rng rng(7);
  std::vector<Eigen::Vector2d> origins;
  for (int i = 0; i < 64; ++i) origins.push_back(cmcl::world::sample_passable(space, [&] { return rng.uniform01(); }));
  constexpr int kBeams = 667;
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::Vector2d o = origins[k++ % origins.size()];
    double sum = 0.0;
    for (int b = 0; b < kBeams; ++b) {
      const double angle = b * (2.0 * M_PI / kBeams);
      const Eigen::Vector2d end = o + 12.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const auto hit = static_tree ? rays.closest(o, end) : cmcl::world::cast_ray_closest(world, o, end);
      sum += hit ? hit->distance_m : 12.0;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kBeams);
}
BENCHMARK(BM_Env2Box2DScan667)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
