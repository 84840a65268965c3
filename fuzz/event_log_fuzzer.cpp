// libFuzzer program: binary event logs, replayed into the filters (fuzz/README.md).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cmcl::fuzz::event_log_input({data, size});
  return 0;
}
