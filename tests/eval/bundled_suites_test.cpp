#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/localization/exchange/compresspp.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <gtest/gtest.h>

namespace cmcl::eval {
namespace {

/// The multimodal suite's promise: at the first message, run with the scenario seed, the observer's
/// belief has two or more modes (exchanges.csv's sender_modes, results.csv's first_sender_modes).
TEST(BundledSuites, MultimodalObserversHoldTwoOrMoreModesAtTheFirstMessage) {
  const auto files = suite_files(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/multimodal", "");
  ASSERT_EQ(files.size(), 16u);
  for (const auto& file : files) {
    RunSpec spec;
    spec.scenario = scenarios::load_scenario(file);
    spec.scenario.duration_s = 15.0;  // every first message is sent before
    spec.methods = {localization::MethodId::of<localization::CompressPP>()};
    eval::Run run(std::move(spec));
    const RunOutcome outcome = run.execute().front();
    ASSERT_FALSE(run.runner()->exchanges().empty()) << file;
    EXPECT_GE(run.runner()->exchanges().front().sender_shape.modes, 2) << file;
    EXPECT_EQ(outcome.robots.at(1).first_sender_modes, run.runner()->exchanges().front().sender_shape.modes) << file;
  }
}

}  // namespace
}  // namespace cmcl::eval
