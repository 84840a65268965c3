#pragma once
/// ROS map_server maps: a YAML file naming a PGM or PNG image (docs/world-format.md).

#include "cmcl/world/occupancy_grid.hpp"

#include <string>
#include <vector>

namespace cmcl::world {

/// How image values become occupancy (map_server `mode`).
enum class MapMode { kTrinary, kScale, kRaw };

/// The keys of a map_server YAML file.
struct RosMapMetadata {
  std::string image;  ///< as written in the YAML, relative to it
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

/// Occupancy of one pixel by the map_server rules: `grey` is the channel average (0..255; in
/// trinary mode the alpha channel is one of the channels averaged, as map_server does), `alpha`
/// in 0..255 (in scale mode a pixel that is not opaque is unknown).
Cell occupancy_of_pixel(double grey, int alpha, const RosMapMetadata& meta);

/// Loads a map_server YAML and its image. Throws InputError naming the file and key.
/// Keys that map_server does not know are returned in `unknown_keys` (not an error).
OccupancyGrid load_ros_map(const std::string& yaml_path, std::vector<std::string>* unknown_keys = nullptr);

/// Writes `grid` as `yaml_path` plus a PGM beside it (map_saver values: occupied 0, free 254,
/// everything else 205; free_thresh 0.196, occupied_thresh 0.65). Returns the PGM's path.
std::string save_ros_map(const OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace cmcl::world
