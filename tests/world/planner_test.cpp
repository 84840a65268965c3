#include "cmcl/core/random.hpp"
#include "cmcl/world/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cmcl::world {
namespace {

TEST(Planner, EmptyGridGivesTheOctileDistance) {
  const OccupancyGrid g(50, 30, 0.1, {0, 0}, Cell::kFree);
  const Traversability space(g, 0.0);
  const Eigen::Vector2d from = g.center_of({2, 3}), to = g.center_of({40, 20});
  const auto path = plan_path(space, from, to);
  ASSERT_TRUE(path);
  const double octile = 0.1 * ((38 - 17) + std::sqrt(2.0) * 17);
  EXPECT_NEAR(path->length_m, octile, 1e-9);
  EXPECT_EQ(path->cells, 39u);
  EXPECT_EQ(path->waypoints_m.front(), from);
  EXPECT_EQ(path->waypoints_m.back(), to);
}

TEST(Planner, NoCornerCutting) {
  // Two occupied cells touching only at a corner: the diagonal between them is closed.
  OccupancyGrid g(3, 3, 1.0, {0, 0}, Cell::kFree);
  g.at({1, 0}) = Cell::kOccupied;
  g.at({0, 1}) = Cell::kOccupied;
  const Traversability space(g, 0.0);
  EXPECT_FALSE(plan_path(space, g.center_of({0, 0}), g.center_of({2, 2})));
  EXPECT_NE(space.region({0, 0}), space.region({1, 1}));
  g.at({0, 1}) = Cell::kFree;
  const Traversability open(g, 0.0);
  const auto path = plan_path(open, g.center_of({0, 0}), g.center_of({1, 1}));
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length_m, 2.0, 1e-12);  // around, not across the corner
}

TEST(Planner, ClearanceBlocksNarrowGapsAndUnknownBlocks) {
  // A wall across the map with a gap of 3 cells (0.3 m).
  OccupancyGrid g(40, 40, 0.1, {0, 0}, Cell::kFree);
  for (int c = 0; c < 40; ++c) {
    if (c < 18 || c > 20) g.at({c, 20}) = Cell::kOccupied;
  }
  const Eigen::Vector2d a = g.center_of({19, 5}), b = g.center_of({19, 35});
  EXPECT_TRUE(plan_path(Traversability(g, 0.0), a, b));
  // The gap centre is 0.2 m (centre to centre) from the wall cells beside it; passing needs
  // clearance + half a cell.
  EXPECT_TRUE(plan_path(Traversability(g, 0.1), a, b));
  EXPECT_FALSE(plan_path(Traversability(g, 0.2), a, b));  // needs a 0.4 m gap
  for (int c = 18; c <= 20; ++c) g.at({c, 20}) = Cell::kUnknown;
  EXPECT_FALSE(plan_path(Traversability(g, 0.0), a, b));
}

TEST(Planner, PathIsOptimalAgainstDijkstraOnRandomGrids) {
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyGrid g(30, 25, 0.1, {0, 0}, Cell::kFree);
    for (auto& c : g.cells) c = rng.uniform01() < 0.25 ? Cell::kOccupied : Cell::kFree;
    const Traversability space(g, 0.0);
    const auto& cells = space.passable_cells();
    const Eigen::Vector2d a = g.center_of(g.cell_of_index(cells[rng.uniform_index(cells.size())]));
    const Eigen::Vector2d b = g.center_of(g.cell_of_index(cells[rng.uniform_index(cells.size())]));
    // Oracle: Bellman-Ford relaxation on the same move set until nothing changes.
    std::vector<double> dist(g.size(), 1e18);
    dist[g.index(g.cell_at(a))] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 0; i < g.size(); ++i) {
        const CellIndex c = g.cell_of_index(i);
        if (!space.passable(c) || dist[i] >= 1e18) continue;
        for (int dc = -1; dc <= 1; ++dc) {
          for (int dr = -1; dr <= 1; ++dr) {
            const CellIndex n{c.col + dc, c.row + dr};
            if ((dc == 0 && dr == 0) || !space.passable(n)) continue;
            if (dc != 0 && dr != 0 && (!space.passable(CellIndex{c.col + dc, c.row}) || !space.passable(CellIndex{c.col, c.row + dr})))
              continue;
            const double d = dist[i] + ((dc != 0 && dr != 0) ? std::sqrt(2.0) : 1.0);
            if (d < dist[g.index(n)] - 1e-12) {
              dist[g.index(n)] = d;
              changed = true;
            }
          }
        }
      }
    }
    const double oracle = dist[g.index(g.cell_at(b))];
    const auto path = plan_path(space, a, b);
    if (oracle >= 1e18) {
      EXPECT_FALSE(path);
    } else {
      ASSERT_TRUE(path);
      EXPECT_NEAR(path->length_m, 0.1 * oracle, 1e-9) << "trial " << trial;
    }
  }
}

TEST(Planner, SamplingIsSeededAndStaysPassable) {
  OccupancyGrid g(60, 60, 0.05, {-1.5, -1.5}, Cell::kFree);
  for (int c = 0; c < 60; ++c) g.at({c, 30}) = Cell::kOccupied;
  const Traversability space(g, 0.2);
  Rng r1(11), r2(11);
  for (int i = 0; i < 500; ++i) {
    const auto p = sample_passable(space, [&] { return r1.uniform01(); });
    const auto q = sample_passable(space, [&] { return r2.uniform01(); });
    EXPECT_EQ(p, q);
    EXPECT_TRUE(space.passable(p));
    EXPECT_GE(std::abs(p.y() - 0.025), 0.2);  // the wall row spans y in [0, 0.05)
  }
}

}  // namespace
}  // namespace cmcl::world
