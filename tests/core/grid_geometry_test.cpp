// One cell-lookup rule for every grid: floor per axis, clamped; the index only inside the grid.

#include "cmcl/core/grid_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cmcl {
namespace {

TEST(GridGeometry, CellAtFloorsEachAxisAndMayLieOutside) {
  const GridGeometry g{40, 20, 0.1, {-1.0, 2.0}};
  EXPECT_EQ(g.cell_at(-0.95, 2.05), (GridCell{0, 0}));
  EXPECT_EQ(g.cell_at(-1.0 + 0.35, 2.0 + 0.25), (GridCell{3, 2}));
  EXPECT_EQ(g.cell_at(-1.05, 1.95), (GridCell{-1, -1}));  // floor, not truncation toward zero
  EXPECT_EQ(g.cell_at(10.0, 2.05), (GridCell{110, 0}));
  EXPECT_FALSE(g.contains(g.cell_at(10.0, 2.05)));
}

TEST(GridGeometry, NonFiniteAndHugeCoordinatesAreFarOutside) {
  const GridGeometry g{40, 20, 0.1, {0.0, 0.0}};
  constexpr double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(g.cell_at(nan, 0.5).col, std::numeric_limits<int>::min());
  EXPECT_EQ(g.cell_at(inf, 0.5).col, std::numeric_limits<int>::max());
  EXPECT_EQ(g.cell_at(-1e300, 0.5).col, std::numeric_limits<int>::min());
  for (const double x : {nan, inf, -inf, 1e300, -1e300}) EXPECT_EQ(g.cell_index(x, 0.5), -1) << x;
}

TEST(GridGeometry, CellIndexIsRowMajorFromTheBottomAndMinusOneOffTheGrid) {
  const GridGeometry g{40, 20, 0.1, {0.0, 0.0}};
  // Every point of a fine lattice over and around the grid: the index of its cell, by brute force.
  for (double y = -0.55; y < 2.6; y += 0.0137) {
    for (double x = -0.55; x < 4.6; x += 0.0173) {
      const double fx = x / 0.1, fy = y / 0.1;
      const bool inside = fx >= 0.0 && fy >= 0.0 && fx < 40 && fy < 20;
      const std::int64_t expected = inside ? static_cast<std::int64_t>(fy) * 40 + static_cast<std::int64_t>(fx) : -1;
      ASSERT_EQ(g.cell_index(x, y), expected) << x << ", " << y;
      if (inside) {
        EXPECT_EQ(g.cell_of_index(static_cast<std::size_t>(expected)), g.cell_at(x, y));
      }
    }
  }
}

}  // namespace
}  // namespace cmcl
