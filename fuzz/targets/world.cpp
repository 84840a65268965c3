#include "targets.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/world/map.hpp"

#include "scratch.hpp"

namespace cmcl::fuzz {

bool world_input(Bytes bytes) {
  const std::string path = write_scratch_file("world.yaml", bytes);
  try {
    world::load_map(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace cmcl::fuzz
