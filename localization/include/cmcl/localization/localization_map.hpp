#pragma once
/// What the filter knows of the map, handed in as plain arrays (no file I/O, no map library):
/// the distance field of the occupied cells and the free cells.

#include "cmcl/core/grid_geometry.hpp"
#include "cmcl/core/random.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace cmcl::localization {

/// The map as the filter sees it.
class LocalizationMap {
 public:
  /// `distance_m`: per cell, distance to the nearest occupied cell (m); `free`: per cell, 1 when free.
  LocalizationMap(const GridGeometry& geometry, std::vector<float> distance_m, std::vector<std::uint8_t> free);

  const GridGeometry& geometry() const { return geometry_; }
  /// Distance to the nearest occupied cell at (x, y), m; `off_map_m` off the grid.
  float distance(double x, double y, float off_map_m) const {
    const std::int64_t i = geometry_.cell_index(x, y);
    return i < 0 ? off_map_m : distance_m_[static_cast<std::size_t>(i)];
  }
  const std::vector<float>& distances() const { return distance_m_; }
  bool is_free(double x, double y) const {
    const std::int64_t i = geometry_.cell_index(x, y);
    return i >= 0 && free_[static_cast<std::size_t>(i)] != 0;
  }
  /// Number of free cells.
  std::size_t free_cell_count() const { return free_cells_.size(); }
  /// A uniform sample of free space: a free cell uniformly, then a uniform point in it.
  Eigen::Vector2d sample_free(Rng& rng) const;

 private:
  GridGeometry geometry_;
  std::vector<float> distance_m_;
  std::vector<std::uint8_t> free_;
  std::vector<std::uint32_t> free_cells_;
};

}  // namespace cmcl::localization
