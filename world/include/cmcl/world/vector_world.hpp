#pragma once
/// The project's own vector world format ("cmcl-world", docs/world-format.md): walls, rectangles,
/// polygons and circles in metres, rasterized for the filter, used exactly for Box2D.

#include "cmcl/world/occupancy_grid.hpp"

#include <string>
#include <vector>

namespace cmcl::world {

/// What fills a closed shape.
enum class Interior { kOccupied, kUnknown, kFree };

/// One shape. Rectangles are stored as their four corners, so every closed shape is a polygon.
struct Shape {
  enum class Type { kWall, kPolygon, kCircle };
  Type type = Type::kWall;
  std::vector<Eigen::Vector2d> points;                 ///< wall polyline, or counter-clockwise polygon vertices, m
  bool closed = false;                                 ///< wall: the last point joins the first
  double band_m = 0.0;                                 ///< wall thickness or polygon outline width, m
  Interior interior = Interior::kOccupied;             ///< polygons only
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  ///< circles only
  double radius_m = 0.0;                               ///< circles only
};

/// A whole vector world.
struct VectorWorld {
  std::string name;
  Eigen::Vector2d extent_min_m = Eigen::Vector2d::Zero();  ///< lower-left corner of the raster
  Eigen::Vector2d extent_max_m = Eigen::Vector2d::Zero();  ///< upper-right corner of the raster
  double resolution_m = 0.05;
  std::vector<std::vector<Eigen::Vector2d>> free_areas;  ///< counter-clockwise polygons
  std::vector<Shape> shapes;                             ///< painted in order
};

/// Parses and validates a cmcl-world file. Throws InputError ("file:line: key: problem").
VectorWorld load_vector_world(const std::string& path);

/// Rasterizes at `resolution_m` (the world's own when <= 0): each cell takes the value of the
/// last shape containing its centre, free areas first, unknown elsewhere.
OccupancyGrid rasterize(const VectorWorld& world, double resolution_m = 0.0);

}  // namespace cmcl::world
