#include "cmcl/sim/scenario_generator.hpp"

#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/simulation.hpp"
#include "cmcl/world/map.hpp"

#include <gtest/gtest.h>

namespace cmcl::sim {
namespace {

/// Env3's west room, as scenarios/suites/env3_real uses it.
constexpr std::array<double, 4> kWestRoom{-2.975, -3.475, 3.025, 2.525};

GeneratorConfig west_room(std::uint64_t seed) {
  GeneratorConfig config;
  config.environment = "env3";
  config.count = 3;
  config.seed = seed;
  config.goals = 2;
  config.min_path_m = 3.0;
  config.start_box = kWestRoom;
  config.group = "west";
  return config;
}

bool inside(const Eigen::Vector2d& p, const std::array<double, 4>& box) {
  return p.x() >= box[0] && p.y() >= box[1] && p.x() <= box[2] && p.y() <= box[3];
}

TEST(ScenarioGenerator, StartBoxKeepsTheRunsInOneRoomAndTheSeedDecides) {
  const auto scenarios = generate_scenarios(west_room(5));
  ASSERT_EQ(scenarios.size(), 3u);
  for (const auto& s : scenarios) {
    EXPECT_EQ(s.group, "west");
    ASSERT_EQ(s.robots.size(), 2u);
    EXPECT_EQ(s.robots[0].filter_init, scenarios::FilterInit::kTracking);
    EXPECT_EQ(s.robots[1].filter_init, scenarios::FilterInit::kDelocalized);
    // The rooms have no doors: every start and goal of both robots is in the west room.
    for (const auto& robot : s.robots) {
      EXPECT_TRUE(inside(robot.start.translation(), kWestRoom)) << s.name;
      for (const auto& goal : robot.goals) EXPECT_TRUE(inside(goal, kWestRoom)) << s.name;
    }
    // What is written reads back as the same scenario.
    EXPECT_EQ(scenarios::write_scenario(scenarios::load_scenario_string(scenarios::write_scenario(s), "s.yaml", "")),
              scenarios::write_scenario(s));
  }
  const auto again = generate_scenarios(west_room(5));
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    EXPECT_EQ(scenarios::write_scenario(again[i]), scenarios::write_scenario(scenarios[i]));
  EXPECT_NE(scenarios::write_scenario(generate_scenarios(west_room(6))[0]), scenarios::write_scenario(scenarios[0]));
}

TEST(ScenarioGenerator, TeamsHaveEveryCameraOnTheirLastRobotsDelocalizedAndStartsApart) {
  GeneratorConfig config;
  config.environment = "env2";
  config.count = 1;
  config.seed = 11;
  config.robots = 8;
  config.delocalized = 3;
  config.min_pairs = 4;
  const auto scenarios = generate_scenarios(config);
  ASSERT_EQ(scenarios.size(), 1u);
  for (const auto& s : scenarios) {
    ASSERT_EQ(s.robots.size(), 8u);
    for (std::size_t k = 0; k < s.robots.size(); ++k) {
      const auto& robot = s.robots[k];
      EXPECT_EQ(robot.name, std::string(1, static_cast<char>('A' + k)));
      EXPECT_TRUE(robot.camera_enabled);
      EXPECT_EQ(robot.drive.pass_offset_m, kTeamPassOffsetM);
      EXPECT_EQ(robot.filter_init, k < 5 ? scenarios::FilterInit::kTracking : scenarios::FilterInit::kDelocalized) << s.name;
      for (std::size_t j = 0; j < k; ++j) EXPECT_GE((robot.start.translation() - s.robots[j].start.translation()).norm(), kStartSpacingM);
    }
    EXPECT_EQ(scenarios::write_scenario(scenarios::load_scenario_string(scenarios::write_scenario(s), "s.yaml", "")),
              scenarios::write_scenario(s));
  }
  EXPECT_EQ(scenarios::write_scenario(generate_scenarios(config)[0]), scenarios::write_scenario(scenarios[0]));
  config.robots = 17;
  EXPECT_THROW(generate_scenarios(config), std::invalid_argument);
  config.robots = 4;
  config.delocalized = 4;
  EXPECT_THROW(generate_scenarios(config), std::invalid_argument);
}

TEST(ScenarioGenerator, MinorityObserversHoldTheirTrueModeAtTheWeightGivenWhenTheySend) {
  GeneratorConfig config;
  config.environment = "env1";
  config.count = 4;
  config.seed = 3;
  config.max_messages = 1;
  config.duration_s = 8.0;
  const auto map = world::load_map(world::resolve_map_path("env1"));
  const auto filter_map = make_localization_map(map.grid);
  for (const auto layout : {DecoyLayout::kRandom, DecoyLayout::kRing, DecoyLayout::kTwins}) {
    config.minority = MinorityObserver{0.2, 4, layout};
    for (const auto& s : generate_scenarios(config)) {
      const auto& a = s.robots[0];
      ASSERT_EQ(a.filter_init, scenarios::FilterInit::kHypotheses);
      ASSERT_EQ(a.prior.size(), 5u);
      EXPECT_EQ(a.prior[0].pose.translation(), a.start.translation());
      EXPECT_EQ(a.prior[0].pose.theta, a.start.theta);
      EXPECT_EQ(a.prior[0].weight, 0.2);
      for (std::size_t i = 1; i < a.prior.size(); ++i) {
        EXPECT_DOUBLE_EQ(a.prior[i].weight, 0.2);
        EXPECT_GE((a.prior[i].pose.translation() - a.start.translation()).norm(), kDecoySeparationM);
        for (std::size_t j = 1; j < i; ++j) {
          const double gap = (a.prior[i].pose.translation() - a.prior[j].pose.translation()).norm();
          const bool twins = layout == DecoyLayout::kTwins && i % 2 == 0 && j == i - 1;
          if (twins)
            EXPECT_NEAR(gap, kTwinGapM, 2e-3);
          else
            EXPECT_GE(gap, kDecoySeparationM);
        }
      }
      EXPECT_EQ(s.exchange.max_messages, 1);
      EXPECT_EQ(s.duration_s, 8.0);
      // One message, sent at once, before A's LiDAR has weighed its prior: A's hypotheses put B
      // within 0.5 m of its truth about as often as the true mode's weight.
      RunnerConfig rc;
      rc.filter.particles = 2000;
      rc.methods = {localization::MethodId::of<localization::Thinning>()};
      LocalizationRunner runner(s, filter_map, rc, s.seed);
      const SimWorld world(s, std::make_shared<const world::Map>(map));
      Simulation(world, s.seed).run(runner);
      ASSERT_EQ(runner.exchanges().size(), 1u) << s.name;
      EXPECT_LT(runner.exchanges()[0].sent_s, 0.5);
      EXPECT_NEAR(runner.exchanges()[0].fidelity.sender_truth_mass.value_or(-1.0), 0.2, 0.1) << s.name;
    }
  }
}

}  // namespace
}  // namespace cmcl::sim
