#include "cmcl/core/random.hpp"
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

TEST(Box2DGeometry, TheStaticTreeCastsExactlyAsTheWorld) {
  // Env2's walls (boxes and discs) and three robots: every ray gets the same distance to the bit
  // and the same fixture from both casts. Half the rays go from free points in all directions;
  // the other half are aimed within 3 mm of where a wall's face meets the disc at its joint,
  // where the two shapes are hit within ULPs of each other and b2World's order decides.
  b2World world(b2Vec2(0, 0));
  const Map map = load_map(resolve_map_path("env2"));
  ASSERT_TRUE(map.vector);
  add_static_geometry(world, map);
  std::vector<Eigen::Vector2d> seams;
  for (const Shape& s : map.vector->shapes) {
    if (s.type != Shape::Type::kWall) continue;
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
      const Eigen::Vector2d d = (s.points[i + 1] - s.points[i]).normalized(), n(-d.y(), d.x());
      for (const Eigen::Vector2d& end : {s.points[i], s.points[i + 1]}) {
        seams.push_back(end + 0.5 * s.band_m * n);
        seams.push_back(end - 0.5 * s.band_m * n);
      }
    }
  }
  ASSERT_GT(seams.size(), 100u);
  std::vector<b2Body*> robots;
  Rng rng(11);
  const auto& g = map.grid;
  const auto free_point = [&] {
    while (true) {
      const Eigen::Vector2d p =
          g.origin_m + Eigen::Vector2d(rng.uniform(0, g.width * g.resolution_m), rng.uniform(0, g.height * g.resolution_m));
      if (g.is_free(p)) return p;
    }
  };
  const RayCaster rays(world);
  for (int i = 0; i < 3; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    const Eigen::Vector2d p = free_point();
    def.position.Set(static_cast<float>(p.x()), static_cast<float>(p.y()));
    b2PolygonShape box;
    box.SetAsBox(0.16f, 0.12f);
    robots.push_back(world.CreateBody(&def));
    robots.back()->CreateFixture(&box, 1.0f);
  }
  int hits = 0, robot_hits = 0, disc_hits = 0;
  for (int k = 0; k < 40000; ++k) {
    const Eigen::Vector2d o = free_point();
    Eigen::Vector2d end;
    if (k % 2 == 0) {
      const double a = rng.uniform(-3.2, 3.2), range = rng.uniform(0.5, 12.0);
      end = o + range * Eigen::Vector2d(std::cos(a), std::sin(a));
    } else {
      const Eigen::Vector2d seam = seams[static_cast<std::size_t>(rng.uniform(0, static_cast<double>(seams.size()))) % seams.size()];
      const Eigen::Vector2d aim = seam + Eigen::Vector2d(rng.uniform(-0.003, 0.003), rng.uniform(-0.003, 0.003));
      end = o + 12.0 * (aim - o).normalized();
    }
    const b2Body* ignore = k % 4 == 0 ? robots[static_cast<std::size_t>(k / 4) % 3] : nullptr;
    const auto expected = cast_ray_closest(world, o, end, ignore);
    const auto got = rays.closest(o, end, ignore);
    ASSERT_EQ(expected.has_value(), got.has_value()) << k;
    if (!expected) continue;
    ++hits;
    robot_hits += expected->fixture->GetBody()->GetType() != b2_staticBody;
    disc_hits += k % 2 == 1 && expected->fixture->GetType() == b2Shape::e_circle;
    ASSERT_EQ(expected->distance_m, got->distance_m) << k;
    ASSERT_EQ(expected->fixture, got->fixture) << k;
  }
  EXPECT_GT(hits, 20000);
  EXPECT_GT(robot_hits, 10);
  EXPECT_GT(disc_hits, 1000);  // the aimed rays do meet the joints
}

}  // namespace
}  // namespace cmcl::world
