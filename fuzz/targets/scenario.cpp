#include "targets.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <string>

namespace cmcl::fuzz {

bool scenario_input(Bytes bytes) {
  const std::string text(bytes.begin(), bytes.end());
  try {
    scenarios::load_scenario_string(text, "fuzz.yaml", CMCL_SOURCE_DIR "/tests/data/scenarios/valid");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace cmcl::fuzz
