#include "cmcl/localization/localization_map.hpp"

#include <cassert>
#include <stdexcept>

namespace cmcl::localization {

LocalizationMap::LocalizationMap(const GridGeometry& geometry, std::vector<float> distance_m, std::vector<std::uint8_t> free)
    : geometry_(geometry), distance_m_(std::move(distance_m)), free_(std::move(free)) {
  const auto cells = static_cast<std::size_t>(geometry.width) * static_cast<std::size_t>(geometry.height);
  if (distance_m_.size() != cells || free_.size() != cells) {
    throw std::invalid_argument("LocalizationMap: distance and free arrays must have width * height cells");
  }
  for (std::size_t i = 0; i < cells; ++i) {
    if (free_[i]) free_cells_.push_back(static_cast<std::uint32_t>(i));
  }
  if (free_cells_.empty()) throw std::invalid_argument("LocalizationMap: the map has no free cell");
}

Eigen::Vector2d LocalizationMap::sample_free(Rng& rng) const {
  const std::uint32_t cell = free_cells_[rng.uniform_index(free_cells_.size())];
  const int col = static_cast<int>(cell % static_cast<std::uint32_t>(geometry_.width));
  const int row = static_cast<int>(cell / static_cast<std::uint32_t>(geometry_.width));
  const double u = rng.uniform01(), v = rng.uniform01();
  return geometry_.origin_m + geometry_.resolution_m * Eigen::Vector2d(col + u, row + v);
}

}  // namespace cmcl::localization
