// libFuzzer program: ROS 2 bags, read as cmcl run --from-bag reads them and run (fuzz/README.md).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cmcl::fuzz::bag_input({data, size});
  return 0;
}
