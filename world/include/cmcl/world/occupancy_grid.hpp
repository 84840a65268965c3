#pragma once
/// Occupancy grid in the ROS convention: cell (0, 0) is the lower-left one, rows go up in y.

#include "cmcl/core/grid_geometry.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace cmcl::world {

/// Value of one cell, the ROS OccupancyGrid convention: 0 free, 100 occupied, -1 unknown.
/// Values 1 to 99 come only from `scale` or `raw` maps: they are neither free nor obstacles
/// (not sampled, not planned through, not walls of the distance field or of Box2D).
enum class Cell : std::int8_t { kFree = 0, kOccupied = 100, kUnknown = -1 };

/// The most cells a map may have: 2^28 (16384 x 16384), one byte each in the grid. Building-scale
/// maps fit: 800 x 800 m at 5 cm is 16000 x 16000 cells (docs/reliability.md states the memory).
inline constexpr double kMaxGridCells = 268435456.0;

/// Whether a grid of `width` x `height` cells (as computed, before any conversion to int) is
/// within kMaxGridCells; false for NaN, infinite or non-positive sizes.
inline bool grid_size_allowed(double width, double height) {
  return width >= 1.0 && height >= 1.0 && width <= kMaxGridCells && height <= kMaxGridCells && width * height <= kMaxGridCells;
}

/// Integer cell coordinates (column, row); row 0 is the bottom of the map.
using CellIndex = GridCell;

/// A 2-D occupancy grid. `origin_m` is the lower-left corner of cell (0, 0) in the map frame.
struct OccupancyGrid : GridGeometry {
  std::vector<Cell> cells;  ///< row-major from the bottom row, size width * height

  OccupancyGrid() = default;
  OccupancyGrid(int width_cells, int height_cells, double resolution, Eigen::Vector2d origin, Cell fill = Cell::kUnknown)
      : GridGeometry{width_cells, height_cells, resolution, origin},
        cells(static_cast<std::size_t>(width_cells) * static_cast<std::size_t>(height_cells), fill) {}

  std::size_t size() const { return cells.size(); }
  Cell at(CellIndex c) const { return cells[index(c)]; }
  Cell& at(CellIndex c) { return cells[index(c)]; }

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
