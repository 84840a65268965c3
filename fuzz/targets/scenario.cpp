#include "targets.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/simulation.hpp"

#include <string>

namespace cmcl::fuzz {

bool scenario_input(Bytes bytes) {
  const std::string text(bytes.begin(), bytes.end());
  try {
    const scenarios::Scenario scenario = scenarios::load_scenario_string(text, "fuzz.yaml", CMCL_SOURCE_DIR "/tests/data/scenarios/valid");
    // Then built as a run builds it: what the reader lets through must not break the simulator.
    sim::check_runnable(scenario);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace cmcl::fuzz
