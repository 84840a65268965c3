#pragma once
/// Shortest paths and free-space sampling on the occupancy grid inflated by a clearance radius.

#include "cmcl/world/distance_field.hpp"
#include "cmcl/world/occupancy_grid.hpp"

#include <optional>
#include <stdexcept>
#include <vector>

namespace cmcl::world {

/// Free cells at least `clearance_m` from every non-free cell (unknown and occupied block).
class Traversability {
 public:
  Traversability(const OccupancyGrid& grid, double clearance_m);

  const OccupancyGrid& grid() const { return *grid_; }
  double clearance_m() const { return clearance_m_; }
  bool passable(CellIndex c) const { return grid_->contains(c) && passable_[grid_->index(c)] != 0; }
  bool passable(const Eigen::Vector2d& p_m) const { return passable(grid_->cell_at(p_m)); }
  /// Indices of the passable cells, ascending.
  const std::vector<std::size_t>& passable_cells() const { return cells_; }
  /// Label of the connected region (8-connected without corner cutting, as the planner moves)
  /// of a passable cell, or -1.
  int region(CellIndex c) const { return passable(c) ? region_[grid_->index(c)] : -1; }

 private:
  const OccupancyGrid* grid_;
  double clearance_m_;
  std::vector<std::uint8_t> passable_;
  std::vector<std::size_t> cells_;
  std::vector<int> region_;
};

/// A path through cell centres from `from` to `to`; waypoints keep only the turns.
struct Path {
  std::vector<Eigen::Vector2d> waypoints_m;  ///< from, turning cell centres, to
  double length_m = 0.0;                     ///< length of the polyline
  std::size_t cells = 0;                     ///< cells visited by the path
};

/// A* with octile costs, no corner cutting and deterministic tie-breaking (lowest f, then lowest
/// h, then lowest cell index). Nothing when either end is not passable or no path exists.
std::optional<Path> plan_path(const Traversability& space, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m);

/// Uniform sample of a passable position: a passable cell uniformly, then a uniform point in it.
/// `uniform01` is any callable returning doubles in [0, 1). Throws std::invalid_argument when no
/// cell is passable.
template <class Uniform01>
Eigen::Vector2d sample_passable(const Traversability& space, Uniform01&& uniform01) {
  const auto& cells = space.passable_cells();
  if (cells.empty()) throw std::invalid_argument("sample_passable: no passable cell");
  const auto k = std::min(cells.size() - 1, static_cast<std::size_t>(uniform01() * static_cast<double>(cells.size())));
  const CellIndex c = space.grid().cell_of_index(cells[k]);
  const double res = space.grid().resolution_m;
  const double u = uniform01();
  const double v = uniform01();
  return space.grid().origin_m + res * Eigen::Vector2d(c.col + u, c.row + v);
}

}  // namespace cmcl::world
