#pragma once
/// The geometry of a map grid, one type for the occupancy grids of the world and the filter's map:
/// `width` x `height` cells of `resolution_m`, cell (0, 0) at the lower-left corner `origin_m`,
/// row-major from the bottom row (the ROS convention), and one rule to find a point's cell.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>

namespace cmcl {

/// Integer cell coordinates (column, row); row 0 is the bottom of the map.
struct GridCell {
  int col = 0;
  int row = 0;
  friend bool operator==(const GridCell&, const GridCell&) = default;
};

struct GridGeometry {
  int width = 0;               ///< cells along x
  int height = 0;              ///< cells along y
  double resolution_m = 0.05;  ///< cell side, m
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();

  /// The cell containing (x, y): floor((x - origin) / resolution) per axis, which may lie outside
  /// the grid. Beyond the int range the coordinate is clamped to it, and NaN reads as far below.
  GridCell cell_at(double x, double y) const {
    return {axis_cell((x - origin_m.x()) / resolution_m), axis_cell((y - origin_m.y()) / resolution_m)};
  }
  GridCell cell_at(const Eigen::Vector2d& p_m) const { return cell_at(p_m.x(), p_m.y()); }
  bool contains(GridCell c) const { return c.col >= 0 && c.row >= 0 && c.col < width && c.row < height; }
  std::size_t index(GridCell c) const {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.col);
  }
  GridCell cell_of_index(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)), static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  /// Index of the cell containing (x, y), or -1 off the grid.
  std::int64_t cell_index(double x, double y) const {
    const GridCell c = cell_at(x, y);
    return contains(c) ? static_cast<std::int64_t>(index(c)) : -1;
  }
  /// Map-frame centre of a cell, m.
  Eigen::Vector2d center_of(GridCell c) const { return origin_m + resolution_m * Eigen::Vector2d(c.col + 0.5, c.row + 0.5); }
  /// Upper-right corner of the grid in the map frame, m.
  Eigen::Vector2d max_corner_m() const { return origin_m + resolution_m * Eigen::Vector2d(width, height); }

 private:
  /// floor(f) as an int, clamped to the int range; NaN gives the lowest int.
  static int axis_cell(double f) {
    if (!(f > -2147483648.0)) return std::numeric_limits<int>::min();
    if (!(f < 2147483647.0)) return std::numeric_limits<int>::max();
    const int i = static_cast<int>(f);
    return f < i ? i - 1 : i;
  }
};

}  // namespace cmcl
