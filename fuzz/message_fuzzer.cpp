// libFuzzer program: exchange message bytes (fuzz/README.md).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cmcl::fuzz::message_input({data, size});
  return 0;
}
