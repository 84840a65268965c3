#include "cmcl/world/geometry.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cmcl::world {
namespace {

const std::vector<Eigen::Vector2d> kUnitSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // counter-clockwise

TEST(Geometry, AreaAndConvexity) {
  EXPECT_DOUBLE_EQ(signed_area(kUnitSquare), 1.0);
  const std::vector<Eigen::Vector2d> clockwise(kUnitSquare.rbegin(), kUnitSquare.rend());
  EXPECT_DOUBLE_EQ(signed_area(clockwise), -1.0);
  EXPECT_TRUE(is_convex(kUnitSquare));
  EXPECT_FALSE(is_convex(std::vector<Eigen::Vector2d>{{0, 0}, {2, 0}, {1, 0.2}, {2, 1}, {0, 1}}));
}

TEST(Geometry, ClipToConvexKeepsThePartInside) {
  // Across the square: x from -1 to 3 on y = 0.5 is inside for x in [0, 1], t in [0.25, 0.5].
  const auto across = clip_to_convex({-1, 0.5}, {3, 0.5}, kUnitSquare);
  ASSERT_TRUE(across);
  EXPECT_DOUBLE_EQ(across->first, 0.25);
  EXPECT_DOUBLE_EQ(across->second, 0.5);
  // Starting inside, leaving through the top at y = 1.
  const auto out = clip_to_convex({0.5, 0.5}, {0.5, 2.5}, kUnitSquare);
  ASSERT_TRUE(out);
  EXPECT_DOUBLE_EQ(out->first, 0.0);
  EXPECT_DOUBLE_EQ(out->second, 0.25);
  // Wholly inside, and missing it: beside it, and parallel to an edge outside.
  const auto inside = clip_to_convex({0.2, 0.2}, {0.8, 0.7}, kUnitSquare);
  ASSERT_TRUE(inside);
  EXPECT_EQ(*inside, (std::pair{0.0, 1.0}));
  EXPECT_FALSE(clip_to_convex({2, 0}, {3, 1}, kUnitSquare));
  EXPECT_FALSE(clip_to_convex({-1, 1.5}, {3, 1.5}, kUnitSquare));
  EXPECT_FALSE(clip_to_convex({-1, 3.05}, {3.05, -1}, kUnitSquare));  // passes the corner (1, 1) outside
}

}  // namespace
}  // namespace cmcl::world
