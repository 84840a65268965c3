#include "cmcl/core/random.hpp"
#include "cmcl/world/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cmcl::world {
namespace {

/// Brute-force oracle: distance from every cell centre to every obstacle centre.
std::vector<double> brute_force(const OccupancyGrid& g, Obstacles obstacles) {
  std::vector<double> out(g.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < g.size(); ++i) {
    for (std::size_t j = 0; j < g.size(); ++j) {
      const Cell c = g.cells[j];
      const bool obstacle = obstacles == Obstacles::kOccupied ? c == Cell::kOccupied : c != Cell::kFree;
      if (obstacle) out[i] = std::min(out[i], (g.center_of(g.cell_of_index(i)) - g.center_of(g.cell_of_index(j))).norm());
    }
  }
  return out;
}

TEST(DistanceField, MatchesBruteForceOnRandomGrids) {
  Rng rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + static_cast<int>(rng.uniform_index(37));
    const int h = 1 + static_cast<int>(rng.uniform_index(29));
    const double density = rng.uniform(0.0, 0.3);
    OccupancyGrid g(w, h, rng.uniform(0.02, 0.2), {rng.uniform(-5, 5), rng.uniform(-5, 5)}, Cell::kFree);
    for (auto& c : g.cells) {
      const double u = rng.uniform01();
      c = u < density ? Cell::kOccupied : u < 1.5 * density ? Cell::kUnknown : Cell::kFree;
    }
    for (const Obstacles kind : {Obstacles::kOccupied, Obstacles::kNotFree}) {
      const auto field = compute_distance_field(g, kind);
      const auto oracle = brute_force(g, kind);
      for (std::size_t i = 0; i < g.size(); ++i) {
        if (std::isinf(oracle[i])) {
          EXPECT_EQ(field.distance_m[i], DistanceField::kNoObstacle_m);
        } else {
          EXPECT_NEAR(field.distance_m[i], oracle[i], 1e-5 * (1.0 + oracle[i])) << "trial " << trial << " cell " << i;
        }
      }
    }
  }
}

TEST(DistanceField, SinglePointIsEuclidean) {
  OccupancyGrid g(50, 40, 0.1, {0, 0}, Cell::kFree);
  g.at({10, 7}) = Cell::kOccupied;
  const auto field = compute_distance_field(g);
  EXPECT_FLOAT_EQ(field.at({10, 7}), 0.0f);
  EXPECT_NEAR(field.at({13, 11}), 0.5, 1e-6);  // 3-4-5 triangle, 0.1 m cells
  EXPECT_NEAR(field.at({49, 39}), 0.1 * std::hypot(39, 32), 1e-5);
}

}  // namespace
}  // namespace cmcl::world
