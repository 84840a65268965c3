#pragma once
/// Box2D static geometry of a map, and closest-hit ray casts against a Box2D world.

#include "cmcl/world/map.hpp"

#include <box2d/box2d.h>

#include <optional>
#include <vector>

namespace cmcl::world {

/// Line segment between two map-frame points, m.
struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

/// Boundary of the occupied cells of `grid`: every cell edge between an occupied cell and a
/// non-occupied one (or the grid's border), collinear neighbours merged into maximal segments.
std::vector<Segment> occupied_boundary(const OccupancyGrid& grid);

/// Adds one static body holding the map's geometry to `world` and returns it: the exact shapes
/// of a vector world, else the merged cell-edge segments of the grid (two-sided edges).
b2Body* add_static_geometry(b2World& world, const Map& map);
b2Body* add_static_geometry(b2World& world, const VectorWorld& vector_world);
b2Body* add_static_geometry(b2World& world, const OccupancyGrid& grid);

/// Adds one static body of solid convex counter-clockwise polygons (at most 8 vertices each),
/// e.g. a scenario's unmapped objects, and returns it.
b2Body* add_solid_polygons(b2World& world, const std::vector<std::vector<Eigen::Vector2d>>& ccw_polygons);

/// Where a ray hit, m, and what.
struct RayHit {
  Eigen::Vector2d point_m;
  double distance_m = 0.0;
  b2Fixture* fixture = nullptr;
};

/// Closest hit of the ray from `from_m` to `to_m`, skipping fixtures of `ignore` (may be null).
std::optional<RayHit> cast_ray_closest(const b2World& world, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m,
                                       const b2Body* ignore = nullptr);

/// The same closest-hit ray casts, faster, for a world whose static fixtures never change: the
/// statics in a tree of their own, built once and rebuilt bottom-up (tighter than the tree Box2D
/// grows while fixtures are added, and without the moving proxies), the moving bodies tested one
/// by one (a handful of robots and walkers). Every shape the ray meets is tried over the whole
/// ray, so its fraction does not depend on the order of the walk. Where two shapes are hit within
/// a few ULPs of each other (a wall's box and the disc at its joint), b2World::RayCast's answer
/// depends on its tree's order, so the cast is handed to cast_ray_closest: the result is always
/// cast_ray_closest's, to the bit and the fixture (docs/models.md, "LiDAR").
class RayCaster {
 public:
  /// Indexes the fixtures of the world's static bodies as they are now; the world must outlive it.
  explicit RayCaster(b2World& world);
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  std::optional<RayHit> closest(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m, const b2Body* ignore = nullptr) const;

  /// A static fixture's child shape, the user data of a tree proxy.
  struct Proxy {
    b2Fixture* fixture;
    int child;
  };

 private:
  b2World* world_;
  b2DynamicTree statics_;
  std::vector<Proxy> proxies_;  ///< the tree's user data points here
};

}  // namespace cmcl::world
