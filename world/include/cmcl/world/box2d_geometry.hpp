#pragma once
/// Box2D static geometry of a map, and closest-hit ray casts against a Box2D world.

#include "cmcl/world/map.hpp"

#include <box2d/box2d.h>

#include <optional>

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

}  // namespace cmcl::world
