// libFuzzer program: results.csv text (fuzz/README.md).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cmcl::fuzz::results_input({data, size});
  return 0;
}
