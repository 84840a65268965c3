#include "cmcl/world/map.hpp"

#include "cmcl/world/ros_map.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <filesystem>

#ifndef CMCL_MAPS_DIR
#error "CMCL_MAPS_DIR must name the folder of the bundled environments"
#endif

namespace cmcl::world {

Map load_map(const std::string& path, double resolution_m) {
  const YamlNode root = YamlNode::load_file(path);
  Map map;
  map.path = path;
  if (root.has("format")) {
    map.vector = load_vector_world(path);
    map.grid = rasterize(*map.vector, resolution_m);
  } else if (root.has("image") || root.has("resolution") || root.has("origin") || root.has("occupied_thresh") || root.has("free_thresh")) {
    std::vector<std::string> unknown;
    map.grid = load_ros_map(path, &unknown);
    for (const auto& key : unknown) map.warnings.push_back(path + ": " + key + ": not a map_server key, ignored");
  } else {
    throw InputError(path, "", "expected a ROS map_server YAML (key 'image') or a cmcl-world file (key 'format')");
  }
  return map;
}

std::string resolve_map_path(const std::string& name) {
  if (name == "env1" || name == "env2" || name == "env3") {
    const std::filesystem::path bundled = std::filesystem::path(CMCL_MAPS_DIR) / (name + ".yaml");
    return bundled.string();
  }
  return name;
}

}  // namespace cmcl::world
