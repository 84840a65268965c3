#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/localization/exchange/compresspp.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <gtest/gtest.h>

#include <map>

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

/// The teams suite: three teams of 2, 4 and 8 robots in each of Env1 and Env2, as generated
/// (every camera on, everyone keeping right, half of each team delocalized).
TEST(BundledSuites, TeamsOfTwoFourAndEightInEnv1AndEnv2) {
  const auto files = suite_files(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/teams", "");
  ASSERT_EQ(files.size(), 18u);
  std::map<std::pair<std::string, std::size_t>, int> teams;
  for (const auto& file : files) {
    const auto s = scenarios::load_scenario(file);
    ++teams[{s.environment, s.robots.size()}];
    std::size_t delocalized = 0;
    for (const auto& r : s.robots) {
      EXPECT_TRUE(r.camera_enabled) << file;
      EXPECT_GT(r.drive.pass_offset_m, 0.0) << file;
      delocalized += r.filter_init == scenarios::FilterInit::kDelocalized;
    }
    EXPECT_EQ(delocalized, s.robots.size() / 2) << file;
  }
  for (const char* env : {"env1", "env2"}) {
    for (const std::size_t n : {2u, 4u, 8u}) EXPECT_EQ((teams[{env, n}]), 3) << env << " " << n;
  }
}

}  // namespace
}  // namespace cmcl::eval
