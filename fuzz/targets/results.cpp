#include "targets.hpp"

#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/results_table.hpp"

#include <stdexcept>
#include <string>

namespace cmcl::fuzz {

bool results_input(Bytes bytes) {
  const std::string text(bytes.begin(), bytes.end());
  try {
    return !eval::parse_results_csv(text, "results.csv").empty();
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace cmcl::fuzz
