#include "cmcl/world/occupancy_grid.hpp"

#include <algorithm>

namespace cmcl::world {

std::size_t OccupancyGrid::count(Cell value) const { return static_cast<std::size_t>(std::count(cells.begin(), cells.end(), value)); }

}  // namespace cmcl::world
