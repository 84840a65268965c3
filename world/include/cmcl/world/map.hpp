#pragma once
/// One entry point for every map file: a ROS map_server YAML or a cmcl-world vector world.

#include "cmcl/world/occupancy_grid.hpp"
#include "cmcl/world/vector_world.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cmcl::world {

/// A loaded map: the grid the filter and planner use, and the exact shapes when the file is a
/// vector world (Box2D is then built from them instead of from the grid).
struct Map {
  std::string path;
  OccupancyGrid grid;
  std::optional<VectorWorld> vector;
  std::vector<std::string> warnings;  ///< e.g. keys map_server does not know
};

/// Loads `path`, deciding the kind by its keys (`format: cmcl-world` or `image`).
/// `resolution_m` > 0 rasterizes a vector world at that resolution. Throws InputError.
Map load_map(const std::string& path, double resolution_m = 0.0);

/// Path of a bundled environment ("env1", "env2", "env3") or `name` itself when it is not one.
std::string resolve_map_path(const std::string& name);

}  // namespace cmcl::world
