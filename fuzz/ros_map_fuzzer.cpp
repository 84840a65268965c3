// libFuzzer program: ROS map_server YAML with its image (fuzz/README.md).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cmcl::fuzz::ros_map_input({data, size});
  return 0;
}
