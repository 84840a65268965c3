#pragma once
/// Exact Euclidean distance field over an occupancy grid.

#include "cmcl/world/occupancy_grid.hpp"

#include <vector>

namespace cmcl::world {

/// Which cells the distances are measured to.
enum class Obstacles {
  kOccupied,  ///< occupied cells only: the likelihood field of the beam-end model
  kNotFree,   ///< every cell that is not free (occupied, unknown, intermediate): planning clearance
};

/// Per-cell distance from the cell's centre to the nearest obstacle cell's centre, m; row-major
/// from the bottom row like the grid. With no obstacle at all, every distance is `kNoObstacle_m`.
struct DistanceField {
  static constexpr float kNoObstacle_m = 1e9f;
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<float> distance_m;

  float at(CellIndex c) const {
    return distance_m[static_cast<std::size_t>(c.row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.col)];
  }
};

/// Exact EDT by the separable lower-envelope algorithm (Felzenszwalb and Huttenlocher 2012), O(cells).
DistanceField compute_distance_field(const OccupancyGrid& grid, Obstacles obstacles = Obstacles::kOccupied);

}  // namespace cmcl::world
