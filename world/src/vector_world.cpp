#include "cmcl/world/vector_world.hpp"

#include "cmcl/world/geometry.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cmcl::world {
namespace {

std::vector<Eigen::Vector2d> read_points(const YamlNode& node, std::size_t min_count) {
  std::vector<Eigen::Vector2d> points;
  for (const YamlNode& p : node.elements()) points.push_back(p.as_vec2());
  if (points.size() < min_count) {
    node.fail("expected at least " + std::to_string(min_count) + " points [x, y], got " + std::to_string(points.size()));
  }
  return points;
}

/// A simple polygon with non-zero area, returned counter-clockwise.
std::vector<Eigen::Vector2d> read_polygon(const YamlNode& node) {
  std::vector<Eigen::Vector2d> points = read_points(node, 3);
  if (!is_simple_polygon(points)) node.fail("degenerate polygon: its edges cross or repeat a vertex");
  if (std::abs(signed_area(points)) < 1e-9) node.fail("degenerate polygon: its area is zero");
  if (signed_area(points) < 0.0) std::reverse(points.begin(), points.end());
  return points;
}

double read_positive(const YamlNode& node) {
  const double v = node.as_double();
  if (!(v > 0.0)) node.fail("expected a positive length in metres, got " + node.as_string());
  return v;
}

Interior read_interior(const YamlNode& shape) {
  const auto node = shape.find("interior");
  if (!node) return Interior::kOccupied;
  const std::string s = node->as_choice({"occupied", "unknown", "free"});
  return s == "unknown" ? Interior::kUnknown : s == "free" ? Interior::kFree : Interior::kOccupied;
}

void read_outline(const YamlNode& node, Shape& shape) {
  if (const auto outline = node.find("outline")) {
    shape.band_m = outline->as_double();
    if (shape.band_m < 0.0) outline->fail("expected an outline width >= 0 m, got " + outline->as_string());
  }
  shape.interior = read_interior(node);
  if (shape.band_m == 0.0 && shape.interior != Interior::kOccupied) {
    node["interior"].fail("a shape without an outline must have interior: occupied");
  }
}

Shape read_shape(const YamlNode& node) {
  Shape shape;
  const std::string type = node["type"].as_choice({"wall", "rectangle", "polygon", "circle"});
  if (type == "wall") {
    node.expect_keys({"type", "points", "thickness", "closed"});
    shape.type = Shape::Type::kWall;
    shape.points = read_points(node["points"], 2);
    for (std::size_t i = 0; i + 1 < shape.points.size(); ++i) {
      if ((shape.points[i + 1] - shape.points[i]).norm() < 1e-9) node["points"].fail("repeated point " + std::to_string(i + 1));
    }
    shape.band_m = read_positive(node["thickness"]);
    shape.closed = node.get_bool("closed", false);
    if (shape.closed && shape.points.size() < 3) node["closed"].fail("a closed wall needs at least 3 points");
  } else if (type == "rectangle") {
    node.expect_keys({"type", "center", "size", "angle_deg", "outline", "interior"});
    shape.type = Shape::Type::kPolygon;
    const Eigen::Vector2d center = node["center"].as_vec2();
    const YamlNode size_node = node["size"];
    const Eigen::Vector2d size = size_node.as_vec2();
    if (!(size.x() > 0.0 && size.y() > 0.0)) size_node.fail("degenerate rectangle: expected a positive width and height");
    const double angle = node.get_double("angle_deg", 0.0) * M_PI / 180.0;
    const Eigen::Vector2d ux(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d uy(-ux.y(), ux.x());
    const Eigen::Vector2d hx = 0.5 * size.x() * ux;
    const Eigen::Vector2d hy = 0.5 * size.y() * uy;
    shape.points = {center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy};
    read_outline(node, shape);
  } else if (type == "polygon") {
    node.expect_keys({"type", "points", "outline", "interior"});
    shape.type = Shape::Type::kPolygon;
    shape.points = read_polygon(node["points"]);
    read_outline(node, shape);
  } else {
    node.expect_keys({"type", "center", "radius"});
    shape.type = Shape::Type::kCircle;
    shape.center_m = node["center"].as_vec2();
    shape.radius_m = read_positive(node["radius"]);
  }
  return shape;
}

}  // namespace

VectorWorld load_vector_world(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  root.expect_keys({"format", "version", "name", "extent", "resolution", "free", "shapes"});
  if (root["format"].as_string() != "cmcl-world") root["format"].fail("expected 'cmcl-world', got '" + root["format"].as_string() + "'");
  root["version"].as_int(1, 1);

  VectorWorld world;
  world.name = root.find("name") ? root["name"].as_string() : std::string();
  const YamlNode extent = root["extent"];
  const auto e = extent.as_numbers(4);
  world.extent_min_m = {e[0], e[1]};
  world.extent_max_m = {e[2], e[3]};
  if (!(e[2] > e[0] && e[3] > e[1])) extent.fail("expected [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin");
  world.resolution_m = read_positive(root["resolution"]);
  const Eigen::Vector2d cells = (world.extent_max_m - world.extent_min_m) / world.resolution_m;
  if (!grid_size_allowed(std::ceil(cells.x()), std::ceil(cells.y()))) {
    std::ostringstream size;
    size << std::ceil(cells.x()) << " x " << std::ceil(cells.y());
    root["resolution"].fail("the extent at this resolution is " + size.str() +
                            " cells, more than the limit of 2^28 = " + std::to_string(static_cast<long long>(kMaxGridCells)) + " cells");
  }

  for (const YamlNode& area : root["free"].elements()) {
    area.expect_keys({"type", "points"});
    area["type"].as_choice({"polygon"});
    world.free_areas.push_back(read_polygon(area["points"]));
  }
  if (const auto shapes = root.find("shapes")) {
    for (const YamlNode& node : shapes->elements()) world.shapes.push_back(read_shape(node));
  }
  return world;
}

namespace {

/// Cells whose centres may lie in the axis-aligned box [lo, hi], clamped to the grid.
struct CellRange {
  int col0, col1, row0, row1;
};

CellRange cells_in_box(const OccupancyGrid& grid, Eigen::Vector2d lo, Eigen::Vector2d hi) {
  const auto a = grid.cell_at(lo);
  const auto b = grid.cell_at(hi);
  return {std::max(a.col, 0), std::min(b.col, grid.width - 1), std::max(a.row, 0), std::min(b.row, grid.height - 1)};
}

template <class Inside>
void paint(OccupancyGrid& grid, std::span<const Eigen::Vector2d> points, double margin, Cell value, Inside&& inside) {
  Eigen::Vector2d lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const CellRange r = cells_in_box(grid, lo.array() - margin, hi.array() + margin);
  for (int row = r.row0; row <= r.row1; ++row) {
    for (int col = r.col0; col <= r.col1; ++col) {
      if (inside(grid.center_of({col, row}))) grid.at({col, row}) = value;
    }
  }
}

Cell cell_of(Interior interior) {
  return interior == Interior::kFree ? Cell::kFree : interior == Interior::kUnknown ? Cell::kUnknown : Cell::kOccupied;
}

}  // namespace

OccupancyGrid rasterize(const VectorWorld& world, double resolution_m) {
  const double res = resolution_m > 0.0 ? resolution_m : world.resolution_m;
  const Eigen::Vector2d size = world.extent_max_m - world.extent_min_m;
  const int width = static_cast<int>(std::lround(std::ceil(size.x() / res - 1e-9)));
  const int height = static_cast<int>(std::lround(std::ceil(size.y() / res - 1e-9)));
  OccupancyGrid grid(width, height, res, world.extent_min_m, Cell::kUnknown);

  for (const auto& area : world.free_areas) {
    paint(grid, area, 0.0, Cell::kFree, [&](const Eigen::Vector2d& p) { return inside_polygon(p, area); });
  }
  for (const Shape& s : world.shapes) {
    const double half = 0.5 * s.band_m;
    switch (s.type) {
      case Shape::Type::kWall:
        paint(grid, s.points, half, Cell::kOccupied,
              [&](const Eigen::Vector2d& p) { return distance_to_polyline(p, s.points, s.closed) <= half; });
        break;
      case Shape::Type::kPolygon:
        paint(grid, s.points, 0.0, cell_of(s.interior), [&](const Eigen::Vector2d& p) { return inside_polygon(p, s.points); });
        if (s.band_m > 0.0) {
          paint(grid, s.points, half, Cell::kOccupied,
                [&](const Eigen::Vector2d& p) { return distance_to_polyline(p, s.points, true) <= half; });
        }
        break;
      case Shape::Type::kCircle: {
        const std::vector<Eigen::Vector2d> c{s.center_m};
        paint(grid, c, s.radius_m, Cell::kOccupied, [&](const Eigen::Vector2d& p) { return (p - s.center_m).norm() <= s.radius_m; });
        break;
      }
    }
  }
  return grid;
}

}  // namespace cmcl::world
