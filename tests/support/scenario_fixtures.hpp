#pragma once
// Scenarios built in code for tests of the simulator and the localizers.

#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/world/map.hpp"

namespace cmcl::testing {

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

}  // namespace cmcl::testing
