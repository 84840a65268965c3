#pragma once
/// What the filter knows of the map, handed in as plain arrays (no file I/O, no map library):
/// the distance field of the occupied cells and the free cells.

#include "cmcl/localization/random.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace cmcl::localization {

/// A grid of `width` x `height` cells of `resolution_m`, cell (0, 0) at the lower-left corner
/// `origin_m`, row-major from the bottom row (the ROS convention).
struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();

  /// Index of the cell containing (x, y), or -1 off the grid.
  std::int64_t cell_index(double x, double y) const {
    const double fx = (x - origin_m.x()) / resolution_m;
    const double fy = (y - origin_m.y()) / resolution_m;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width && fy < height)) return -1;
    return static_cast<std::int64_t>(fy) * width + static_cast<std::int64_t>(fx);
  }
};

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
