#pragma once
/// Occupancy grid in the ROS convention: cell (0, 0) is the lower-left one, rows go up in y.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace cmcl::world {

/// Value of one cell, the ROS OccupancyGrid convention: 0 free, 100 occupied, -1 unknown.
/// Values 1 to 99 come only from `scale` or `raw` maps: they are neither free nor obstacles
/// (not sampled, not planned through, not walls of the distance field or of Box2D).
enum class Cell : std::int8_t { kFree = 0, kOccupied = 100, kUnknown = -1 };

/// Integer cell coordinates (column, row); row 0 is the bottom of the map.
struct CellIndex {
  int col = 0;
  int row = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

/// A 2-D occupancy grid. `origin_m` is the lower-left corner of cell (0, 0) in the map frame.
struct OccupancyGrid {
  int width = 0;               ///< cells along x
  int height = 0;              ///< cells along y
  double resolution_m = 0.05;  ///< cell side, m
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<Cell> cells;  ///< row-major from the bottom row, size width * height

  OccupancyGrid() = default;
  OccupancyGrid(int width_cells, int height_cells, double resolution, Eigen::Vector2d origin, Cell fill = Cell::kUnknown)
      : width(width_cells),
        height(height_cells),
        resolution_m(resolution),
        origin_m(origin),
        cells(static_cast<std::size_t>(width_cells) * static_cast<std::size_t>(height_cells), fill) {}

  std::size_t size() const { return cells.size(); }
  std::size_t index(CellIndex c) const {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.col);
  }
  CellIndex cell_of_index(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)), static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  bool contains(CellIndex c) const { return c.col >= 0 && c.row >= 0 && c.col < width && c.row < height; }
  Cell at(CellIndex c) const { return cells[index(c)]; }
  Cell& at(CellIndex c) { return cells[index(c)]; }

  /// Cell containing the map-frame point `p_m` (may lie outside the grid).
  CellIndex cell_at(const Eigen::Vector2d& p_m) const {
    return {static_cast<int>(std::floor((p_m.x() - origin_m.x()) / resolution_m)),
            static_cast<int>(std::floor((p_m.y() - origin_m.y()) / resolution_m))};
  }
  /// Map-frame centre of a cell, m.
  Eigen::Vector2d center_of(CellIndex c) const { return origin_m + resolution_m * Eigen::Vector2d(c.col + 0.5, c.row + 0.5); }
  /// Upper-right corner of the grid in the map frame, m.
  Eigen::Vector2d max_corner_m() const { return origin_m + resolution_m * Eigen::Vector2d(width, height); }

  /// True when `p_m` lies in a free cell of the grid.
  bool is_free(const Eigen::Vector2d& p_m) const {
    const CellIndex c = cell_at(p_m);
    return contains(c) && at(c) == Cell::kFree;
  }
  /// Number of cells holding exactly `value`.
  std::size_t count(Cell value) const;
  /// Area of the free cells, m^2.
  double free_area_m2() const { return static_cast<double>(count(Cell::kFree)) * resolution_m * resolution_m; }
};

}  // namespace cmcl::world
