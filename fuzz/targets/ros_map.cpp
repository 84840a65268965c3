#include "targets.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/world/ros_map.hpp"

#include "scratch.hpp"

#include <filesystem>
#include <string_view>
#include <vector>

namespace cmcl::fuzz {

bool ros_map_input(Bytes bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::size_t cut = text.find(kImageSeparator);
  // Without an image part, no map.pgm: the loader must report the missing file.
  std::filesystem::remove(scratch_dir() / "map.pgm");
  if (cut != std::string_view::npos) write_scratch_file("map.pgm", bytes.subspan(cut + sizeof kImageSeparator - 1));
  const std::string path = write_scratch_file("map.yaml", bytes.first(cut == std::string_view::npos ? bytes.size() : cut));
  try {
    std::vector<std::string> unknown_keys;
    world::load_ros_map(path, &unknown_keys);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace cmcl::fuzz
