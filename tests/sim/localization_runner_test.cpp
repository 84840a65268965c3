#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/simulation.hpp"
#include "scenario_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace cmcl::sim {
namespace {

double position_error(const TimedPose& truth, const TimedPose& estimate) {
  return (truth.pose.translation() - estimate.pose.translation()).norm();
}
double heading_error(const TimedPose& truth, const TimedPose& estimate) {
  return std::abs(wrap_angle(truth.pose.theta - estimate.pose.theta));
}

/// One robot driving across the asymmetric room with a globally initialised filter.
scenarios::Scenario asymmetric_scenario(std::uint64_t seed) {
  scenarios::Scenario s = testing::on_test_world("asymmetric", "asymmetric_room.yaml", seed, 40.0);
  scenarios::RobotSpec r;
  r.name = "R";
  r.start = {-2.4, -1.7, 0.3};
  r.goals = {{0.9, 0.1}, {2.4, -0.5}, {-1.0, 0.5}};
  r.filter_init = scenarios::FilterInit::kGlobal;
  s.robots = {r};
  return s;
}

struct RunResult {
  std::vector<TimedPose> truth, estimate;
};

RunResult run(const scenarios::Scenario& scenario, int particles, int threads, std::uint64_t seed, int robot = 0) {
  const SimWorld world(scenario);
  const auto map = make_localization_map(world.map().grid);
  RunnerConfig config;
  config.filter.particles = particles;
  config.filter.threads = threads;
  LocalizationRunner runner(scenario, map, config, seed);
  Simulation simulation(world, seed);
  simulation.run(runner);
  return {runner.ground_truth(robot), runner.estimates(robot)};
}

TEST(LocalizationRunner, GlobalLocalizationConvergesInAnAsymmetricWorld) {
  int converged = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = run(asymmetric_scenario(seed), 10000, 2, seed);  // the paper's particle count
    ASSERT_EQ(r.truth.size(), r.estimate.size());
    const bool ok = position_error(r.truth.back(), r.estimate.back()) < 0.3 && heading_error(r.truth.back(), r.estimate.back()) < 0.3;
    converged += ok;
    if (!ok) std::cout << "seed " << seed << ": final error " << position_error(r.truth.back(), r.estimate.back()) << " m\n";
  }
  EXPECT_GE(converged, 9);
}

TEST(LocalizationRunner, TrackingStaysConvergedAlongAWholeScenario) {
  const auto scenario = testing::two_robots_env1(4);
  const auto r = run(scenario, 2000, 1, 4, 0);
  double worst = 0.0, worst_heading = 0.0;
  for (std::size_t k = 0; k < r.truth.size(); ++k) {
    worst = std::max(worst, position_error(r.truth[k], r.estimate[k]));
    worst_heading = std::max(worst_heading, heading_error(r.truth[k], r.estimate[k]));
  }
  EXPECT_LT(worst, 0.3);
  EXPECT_LT(worst_heading, 0.3);
}

TEST(LocalizationRunner, SameResultsForOneAndTwoThreads) {
  const auto scenario = testing::two_robots_env1(2, 10.0);
  const auto one = run(scenario, 3000, 1, 2, 1);
  const auto two = run(scenario, 3000, 2, 2, 1);
  ASSERT_EQ(one.estimate.size(), two.estimate.size());
  for (std::size_t k = 0; k < one.estimate.size(); ++k) {
    EXPECT_EQ(one.estimate[k].pose.x, two.estimate[k].pose.x);
    EXPECT_EQ(one.estimate[k].pose.theta, two.estimate[k].pose.theta);
  }
}

}  // namespace
}  // namespace cmcl::sim

namespace cmcl::sim {
namespace {

TEST(LocalizationRunner, ExchangesFlowBothWaysBetweenThreeRobots) {
  const auto scenario = testing::three_robots_env1();
  const SimWorld world(scenario);
  const auto map = make_localization_map(world.map().grid);
  RunnerConfig config;
  config.filter.particles = 1000;
  config.methods = {localization::MethodId::of<localization::Thinning>()};
  LocalizationRunner runner(scenario, map, config, 8);
  Simulation simulation(world, 8);
  simulation.run(runner);
  std::set<std::pair<int, int>> pairs;
  for (const auto& e : runner.exchanges()) {
    pairs.insert({e.sender, e.receiver});
    EXPECT_NE(e.sender, e.receiver);
    EXPECT_EQ(e.message.receiver, e.receiver);
    EXPECT_TRUE(e.delivered_s.has_value());
  }
  EXPECT_GE(pairs.size(), 3u);
  EXPECT_TRUE(std::any_of(pairs.begin(), pairs.end(), [](const auto& p) { return p.first != 0; }));   // not only A sends
  EXPECT_TRUE(std::any_of(pairs.begin(), pairs.end(), [](const auto& p) { return p.second == 0; }));  // A receives too
  for (int r = 0; r < 3; ++r) {
    const bool got = std::any_of(pairs.begin(), pairs.end(), [r](const auto& p) { return p.second == r; });
    EXPECT_EQ(runner.first_message_s(r).has_value(), got) << r;
  }
}

TEST(LocalizationRunner, MutualExchangesHaveTheDetectedRobotReply) {
  // Only A's camera is on: with the observer policy only A sends; mutual, B answers every message
  // at the same time, with its own belief, except with Prorok's method, which cannot.
  auto scenario = testing::two_robots_env1(4, 20.0);
  const SimWorld world(scenario);
  const auto map = make_localization_map(world.map().grid);
  RunnerConfig config;
  config.filter.particles = 1000;
  config.methods = {localization::MethodId::of<localization::Thinning>(), localization::MethodId::of<localization::Prorok>()};
  const auto exchanges_with = [&](scenarios::ExchangeDirection direction) {
    scenario.exchange.direction = direction;
    LocalizationRunner runner(scenario, map, config, 4);
    Simulation simulation(world, 4);
    simulation.run(runner);
    return std::pair{runner.exchanges(0), runner.exchanges(1)};
  };
  const auto [observer, observer_prorok] = exchanges_with(scenarios::ExchangeDirection::kObserver);
  const auto [mutual, mutual_prorok] = exchanges_with(scenarios::ExchangeDirection::kMutual);
  ASSERT_GE(observer.size(), 2u);
  ASSERT_EQ(mutual.size(), 2 * observer.size());
  for (std::size_t k = 0; k < observer.size(); ++k) {
    const auto& sent = mutual[2 * k];
    const auto& reply = mutual[2 * k + 1];
    EXPECT_EQ(sent.sender, 0);
    EXPECT_FALSE(sent.message.reply);
    EXPECT_EQ(sent.sent_s, observer[k].sent_s);
    EXPECT_EQ(reply.sender, 1);
    EXPECT_EQ(reply.receiver, 0);
    EXPECT_TRUE(reply.message.reply);
    EXPECT_EQ(reply.sent_s, sent.sent_s);
    EXPECT_EQ(reply.message.range_m, sent.message.range_m);  // the observer's detection
  }
  EXPECT_EQ(mutual_prorok.size(), observer_prorok.size());
}

TEST(LocalizationRunner, TheOriginalsFilterStartsAndStaleVariances) {
  // Two robots on Env1, A tracking and B delocalized at its first detection, as the paper's.
  auto scenario = testing::two_robots_env1(4, 20.0);
  const SimWorld world(scenario);
  const auto map = make_localization_map(world.map().grid);
  RunnerConfig config;
  config.filter.particles = 1000;
  config.methods = {localization::MethodId::of<localization::Thinning>(), localization::MethodId::of<localization::KMeans>()};
  const auto spread = [](const localization::ParticleFilter& f) { return localization::belief_shape(f.particles()).spread_m; };
  {
    LocalizationRunner paper(scenario, map, config, 4);
    EXPECT_LT(spread(paper.filter(0)), 0.5);  // A tracks
    Simulation(world, 4).run(paper);
    EXPECT_GE(paper.delocalized_at_s(1), 0.0);
    for (const auto& e : paper.exchanges(0)) EXPECT_FALSE(e.message.stale_variance_m2);
  }
  scenario.original.filter_starts = true;
  scenario.original.point_fusion = true;
  scenario.original.sensor_model = true;
  LocalizationRunner original(scenario, map, config, 4);
  // The original's sensor model: sharper for the observer than for the robot it delocalizes, clipped at 20 m.
  EXPECT_EQ(original.filter(0).config().beam.sigma_m, 0.15);
  EXPECT_EQ(original.filter(1).config().beam.sigma_m, 0.3);
  EXPECT_EQ(original.filter(1).config().beam.max_distance_m, 20.0);
  EXPECT_GT(spread(original.filter(0)), 3.0);  // A starts uniform
  const auto initial = original.filter(0).stale_variance();
  Simulation(world, 4).run(original);
  EXPECT_LT(original.delocalized_at_s(1), 0.0);  // B runs from t = 0: never re-initialised
  ASSERT_FALSE(original.exchanges(0).empty());
  // Thinning's messages carry A's stale variance: its uniform start's until a prediction redraws a
  // particle, then 0; K-means' carry none.
  for (const auto& e : original.exchanges(0)) {
    ASSERT_TRUE(e.message.stale_variance_m2);
    const float v = (*e.message.stale_variance_m2)[0];
    EXPECT_TRUE(v == 0.0f || v == static_cast<float>(initial[0])) << v;
  }
  EXPECT_EQ((*original.exchanges(0).back().message.stale_variance_m2)[0], 0.0f);
  for (const auto& e : original.exchanges(1)) EXPECT_FALSE(e.message.stale_variance_m2);
}

TEST(LocalizationRunner, TheOriginalsGateHoldsBackTheFirstDetectionToo) {
  auto scenario = testing::two_robots_env1(4, 30.0);
  const SimWorld world(scenario);
  const auto map = make_localization_map(world.map().grid);
  RunnerConfig config;
  config.filter.particles = 500;
  config.methods = {localization::MethodId::of<localization::Thinning>()};
  LocalizationRunner paper(scenario, map, config, 4);
  Simulation(world, 4).run(paper);
  scenario.original.exchange_gate = true;
  LocalizationRunner original(scenario, map, config, 4);
  Simulation(world, 4).run(original);
  ASSERT_FALSE(paper.exchanges().empty());
  const double first_detection = paper.detections().front().t_s;
  EXPECT_EQ(paper.exchanges().front().sent_s, first_detection);  // the paper's gate lets the first through
  ASSERT_FALSE(original.exchanges().empty());
  EXPECT_GT(original.exchanges().front().sent_s, first_detection);  // the original waits for 1 m of motion
  EXPECT_LE(original.exchanges().size(), paper.exchanges().size() + 1);
}

TEST(LocalizationRunner, MethodsSideBySideShareFiltersUntilTheirFirstMessage) {
  // A tracks and never receives; B is delocalized by A's detection and receives from A.
  const auto scenario = testing::two_robots_env1(5, 30.0);
  const SimWorld world(scenario);
  const auto map = make_localization_map(world.map().grid);
  RunnerConfig config;
  config.filter.particles = 1000;
  config.methods = localization::MethodId::all();
  LocalizationRunner together(scenario, map, config, 5);
  Simulation(world, 5).run(together);
  const std::size_t methods = config.methods.size();
  for (std::size_t m = 0; m < methods; ++m) {
    RunnerConfig one = config;
    one.methods = {config.methods[m]};
    LocalizationRunner alone(scenario, map, one, 5);
    Simulation(world, 5).run(alone);
    const std::string name(config.methods[m].name());
    for (int r = 0; r < 2; ++r) {
      const auto& a = together.estimates(r, m);
      const auto& b = alone.estimates(r);
      ASSERT_EQ(a.size(), b.size()) << name;
      for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].pose.x, b[k].pose.x) << name << " robot " << r << " sample " << k;
        ASSERT_EQ(a[k].pose.y, b[k].pose.y) << name << " robot " << r << " sample " << k;
        ASSERT_EQ(a[k].pose.theta, b[k].pose.theta) << name << " robot " << r << " sample " << k;
      }
      EXPECT_EQ(together.first_message_s(r, m), alone.first_message_s(r)) << name;
    }
    ASSERT_EQ(together.exchanges(m).size(), alone.exchanges().size()) << name;
    for (std::size_t k = 0; k < alone.exchanges().size(); ++k) {
      EXPECT_EQ(together.exchanges(m)[k].bytes, alone.exchanges()[k].bytes) << name;
      EXPECT_EQ(together.exchanges(m)[k].delivered_s, alone.exchanges()[k].delivered_s) << name;
    }
  }
  // A's filter is one for all methods; B's is the shared one (still MCL's) plus one per method
  // that delivered it a message.
  ASSERT_TRUE(config.methods.front().is_mcl());
  ASSERT_FALSE(together.exchanges(1).empty());
  EXPECT_EQ(together.distinct_filters(), 1 + methods);
  EXPECT_EQ(&together.filter(0, 0), &together.filter(0, methods - 1));
}

}  // namespace
}  // namespace cmcl::sim
