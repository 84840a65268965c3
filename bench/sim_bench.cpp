// Simulation without localization (docs/benchmarks.md): the demo scenario, sim seconds per wall second.

#include "cmcl/scenarios/scenario_io.hpp"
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

}  // namespace

BENCHMARK_MAIN();
