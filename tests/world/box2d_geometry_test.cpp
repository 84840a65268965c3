#include "cmcl/localization/random.hpp"
#include "cmcl/world/box2d_geometry.hpp"
#include "cmcl/world/geometry.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cmcl::world {
namespace {

OccupancyGrid room_grid() {
  // 40 x 30 cells of 0.05 m at origin (-1, -0.5): a block of occupied cells and a border wall.
  OccupancyGrid g(40, 30, 0.05, {-1.0, -0.5}, Cell::kFree);
  for (int c = 0; c < 40; ++c) g.at({c, 0}) = g.at({c, 29}) = Cell::kOccupied;
  for (int r = 0; r < 30; ++r) g.at({0, r}) = g.at({39, r}) = Cell::kOccupied;
  for (int c = 20; c < 25; ++c) {
    for (int r = 10; r < 14; ++r) g.at({c, r}) = Cell::kOccupied;
  }
  return g;
}

TEST(Box2DGeometry, BoundarySegmentsAreMerged) {
  OccupancyGrid g(10, 10, 0.1, {0, 0}, Cell::kFree);
  for (int c = 2; c < 8; ++c) g.at({c, 5}) = Cell::kOccupied;  // one straight wall, one cell thick
  const auto segments = occupied_boundary(g);
  ASSERT_EQ(segments.size(), 4u);  // top, bottom and the two ends
  double total = 0;
  for (const auto& s : segments) total += (s.b - s.a).norm();
  EXPECT_NEAR(total, 2 * 0.6 + 2 * 0.1, 1e-12);
}

TEST(Box2DGeometry, RaysStopAtTheCellEdgeOfAxisAlignedWalls) {
  const OccupancyGrid g = room_grid();
  b2World world(b2Vec2(0, 0));
  add_static_geometry(world, g);
  const Eigen::Vector2d o = g.origin_m + Eigen::Vector2d(0.5, 0.3);  // inside, left of the block
  // Block spans columns 20..24 (x from origin +1.0 to +1.25) and rows 10..13 (y +0.5 to +0.7).
  const auto east = cast_ray_closest(world, o + Eigen::Vector2d(0, 0.3), o + Eigen::Vector2d(5, 0.3));
  ASSERT_TRUE(east);
  EXPECT_NEAR(east->point_m.x(), g.origin_m.x() + 1.0, 1e-4);
  const auto north = cast_ray_closest(world, o, o + Eigen::Vector2d(0, 5));
  ASSERT_TRUE(north);
  EXPECT_NEAR(north->point_m.y(), g.origin_m.y() + 29 * 0.05, 1e-4);  // lower edge of the top wall
  const auto west = cast_ray_closest(world, o, o - Eigen::Vector2d(5, 0));
  ASSERT_TRUE(west);
  EXPECT_NEAR(west->point_m.x(), g.origin_m.x() + 0.05, 1e-4);
  const auto south = cast_ray_closest(world, o + Eigen::Vector2d(0.6, 0), o + Eigen::Vector2d(0.6, -5));
  ASSERT_TRUE(south);
  EXPECT_NEAR(south->point_m.y(), g.origin_m.y() + 0.05, 1e-4);
  // From above the block, straight down onto its top edge.
  const auto down = cast_ray_closest(world, g.origin_m + Eigen::Vector2d(1.1, 1.2), g.origin_m + Eigen::Vector2d(1.1, -1));
  ASSERT_TRUE(down);
  EXPECT_NEAR(down->point_m.y(), g.origin_m.y() + 0.7, 1e-4);
  EXPECT_NEAR(down->distance_m, 0.5, 1e-4);
}

TEST(Box2DGeometry, RaysMatchAnExactOracleOnAVectorWorld) {
  testing::TempDir dir;
  const std::string text = R"(format: cmcl-world
version: 1
extent: [-3, -3, 3, 3]
resolution: 0.05
free:
  - {type: polygon, points: [[-3, -3], [3, -3], [3, 3], [-3, 3]]}
shapes:
  - {type: rectangle, center: [1.5, 0.0], size: [0.4, 2.0], outline: 0.1, interior: unknown}
  - {type: polygon, points: [[-2, 1], [-1, 1], [-1.5, 2.0], [-1.4, 1.3]]}
  - {type: circle, center: [0, -2], radius: 0.3}
)";
  const Map map = load_map(dir.write("w.yaml", text));
  b2World world(b2Vec2(0, 0));
  add_static_geometry(world, *map.vector);
  // Rectangle outline: outer face at x = 1.5 - 0.2 - 0.05 = 1.25.
  auto hit = cast_ray_closest(world, {0, 0.3}, {3, 0.3});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point_m.x(), 1.25, 1e-5);
  // Circle: a ray at x = 0 from the origin down hits at y = -1.7.
  hit = cast_ray_closest(world, {0, 0}, {0, -3});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point_m.y(), -1.7, 1e-5);
  // Non-convex solid polygon (a chain loop): its bottom edge y = 1 between x = -2 and -1.
  hit = cast_ray_closest(world, {-1.5, 0}, {-1.5, 3});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point_m.y(), 1.0, 1e-5);
  // A ray that misses everything.
  EXPECT_FALSE(cast_ray_closest(world, {0, 0}, {0, 2.5}));
}

TEST(Box2DGeometry, IgnoredBodyIsSkipped) {
  b2World world(b2Vec2(0, 0));
  OccupancyGrid g(20, 20, 0.1, {0, 0}, Cell::kFree);
  for (int r = 0; r < 20; ++r) g.at({15, r}) = Cell::kOccupied;
  add_static_geometry(world, g);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(0.5f, 1.0f);
  b2Body* robot = world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(0.16f, 0.12f);
  robot->CreateFixture(&box, 1.0f);
  // From behind the robot: its back face at x = 0.34 is hit unless its body is ignored.
  const auto own = cast_ray_closest(world, {0.0, 1.0}, {3.0, 1.0});
  ASSERT_TRUE(own);
  EXPECT_NEAR(own->point_m.x(), 0.34, 1e-5);
  EXPECT_EQ(own->fixture->GetBody(), robot);
  const auto through = cast_ray_closest(world, {0.0, 1.0}, {3.0, 1.0}, robot);
  ASSERT_TRUE(through);
  EXPECT_NEAR(through->point_m.x(), 1.5, 1e-5);
}

}  // namespace
}  // namespace cmcl::world
