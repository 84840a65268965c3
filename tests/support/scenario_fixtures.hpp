#pragma once
// Scenarios built in code for tests of the simulator and the localizers.

#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/world/map.hpp"

namespace cmcl::testing {

/// A scenario without robots on a world of tests/data/worlds (the file name, e.g. "corridor.yaml").
inline scenarios::Scenario on_test_world(const std::string& name, const std::string& world_file, std::uint64_t seed, double duration_s) {
  scenarios::Scenario s;
  s.name = name;
  s.map_path = std::string(CMCL_TEST_DATA_DIR) + "/worlds/" + world_file;
  s.environment = s.map_path;
  s.seed = seed;
  s.duration_s = duration_s;
  return s;
}

/// Two robots in Env1's open hall: A drives east along y = 2 and sees B, which drives north.
inline scenarios::Scenario two_robots_env1(std::uint64_t seed = 1, double duration_s = 30.0) {
  scenarios::Scenario s;
  s.name = "two_robots_env1";
  s.environment = "env1";
  s.map_path = world::resolve_map_path("env1");
  s.seed = seed;
  s.duration_s = duration_s;
  scenarios::RobotSpec a;
  a.name = "A";
  a.start = {-6.0, 2.0, 0.0};
  a.goals = {{2.0, 2.0}};
  a.filter_init = scenarios::FilterInit::kTracking;
  scenarios::RobotSpec b;
  b.name = "B";
  b.start = {0.5, -1.0, 1.5707963267948966};
  b.goals = {{0.5, 5.5}};
  b.camera_enabled = false;
  b.filter_init = scenarios::FilterInit::kDelocalized;
  s.robots = {a, b};
  return s;
}

/// Three robots that all see someone: B waits ahead of A, facing it; C looks north at A's goal.
/// Every camera is on; B is delocalized, A and C track.
inline scenarios::Scenario three_robots_env1(std::uint64_t seed = 8, double duration_s = 25.0) {
  auto scenario = two_robots_env1(seed, duration_s);
  for (auto& r : scenario.robots) r.camera_enabled = true;
  scenario.robots[1].start = {4.0, 2.6, 3.141592653589793};
  scenario.robots[1].goals = {{3.4, 2.6}};
  scenarios::RobotSpec c = scenario.robots[1];
  c.name = "C";
  c.start = {3.0, -3.0, 1.5707963267948966};
  c.goals = {{3.0, -2.5}};
  c.filter_init = scenarios::FilterInit::kTracking;
  scenario.robots.push_back(c);
  return scenario;
}

/// Eight robots in a corridor 1.2 m wide (tests/data/worlds/corridor.yaml), four driving east and
/// four west, each group in a file 1 m apart; every robot keeps right (drive.pass_offset_m).
inline scenarios::Scenario corridor_traffic(double pass_offset_m, std::uint64_t seed = 5) {
  scenarios::Scenario s = on_test_world("corridor_traffic", "corridor.yaml", seed, 90.0);
  for (int k = 0; k < 8; ++k) {
    const bool east = k < 4;
    const double first = 4.0 + (k % 4);  // the first of a file drives farthest
    scenarios::RobotSpec r;
    r.name = std::string(1, static_cast<char>('A' + k));
    r.start = {east ? -first : first, 0.0, east ? 0.0 : 3.141592653589793};
    r.goals = {{east ? 11.0 - first : first - 11.0, 0.0}};
    r.filter_init = scenarios::FilterInit::kTracking;
    r.drive.pass_offset_m = pass_offset_m;
    s.robots.push_back(r);
  }
  return s;
}

}  // namespace cmcl::testing
