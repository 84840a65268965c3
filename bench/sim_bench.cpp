// Simulation (docs/benchmarks.md): the demo scenario without localization, and a team of eight
// with every filter and the exchange in the loop; sim seconds per wall second.

#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/simulation.hpp"

#include <benchmark/benchmark.h>

namespace {

const std::string kDemo = std::string(CMCL_SOURCE_DIR) + "/scenarios/demo.yaml";

void BM_SimulateDemo(benchmark::State& state) {
  const auto scenario = cmcl::scenarios::load_scenario(kDemo);
  const cmcl::sim::SimWorld world(scenario);
  world.space(scenario.robots[0].drive.clearance_m);  // planner space built once, outside the loop
  double sim_s = 0.0;
  for (auto _ : state) {
    cmcl::sim::Simulation simulation(world, scenario.seed);
    cmcl::sim::EventSink discard;
    simulation.run(discard);
    sim_s = simulation.time_s();
  }
  state.counters["sim_s"] = sim_s;
  state.counters["real_time_factor"] = benchmark::Counter(sim_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateDemo)->Unit(benchmark::kMillisecond);

/// The first 30 s of an eight-robot team of the teams suite: 10000 particles per robot, Compress++,
/// weighting threads per filter as the argument.
void BM_TeamOfEight(benchmark::State& state) {
  auto scenario = cmcl::scenarios::load_scenario(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/teams/env1_team8/env1_team8_00.yaml");
  scenario.duration_s = 30.0;
  const cmcl::sim::SimWorld world(scenario);
  const auto map = cmcl::sim::make_localization_map(world.map().grid);
  cmcl::sim::RunnerConfig config;
  config.filter.particles = 10000;
  config.filter.threads = static_cast<int>(state.range(0));
  config.methods = {*cmcl::localization::MethodId::parse("compresspp")};
  double sim_s = 0.0;
  for (auto _ : state) {
    cmcl::sim::LocalizationRunner runner(scenario, map, config, scenario.seed);
    cmcl::sim::Simulation simulation(world, scenario.seed);
    simulation.run(runner);
    sim_s = simulation.time_s();
  }
  state.counters["sim_s"] = sim_s;
  state.counters["real_time_factor"] = benchmark::Counter(sim_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TeamOfEight)->Arg(1)->Arg(2)->Iterations(2)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
