// The cost of bags (docs/ros.md, docs/benchmarks.md "Bags"): the demo's 50 simulated seconds
// replayed with and without the bag recorder (the difference is what --bag adds to a run, before
// the filters' particles and estimates), and the bag read back as cmcl run --from-bag reads it.

#include "cmcl/eval/bag_recording.hpp"
#include "cmcl/eval/bag_replay.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace cmcl {
namespace {

struct Demo {
  scenarios::Scenario scenario = scenarios::load_scenario(CMCL_SOURCE_DIR "/scenarios/demo.yaml");
  std::shared_ptr<sim::EventRecording> events = std::make_shared<sim::EventRecording>();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "cmcl-bag-bench";
  Demo() {
    eval::RunSpec spec;
    spec.scenario = scenario;
    spec.localize = false;
    eval::Run(spec).execute({events.get()});
    std::filesystem::create_directories(dir);
  }
  ~Demo() { std::filesystem::remove_all(dir); }
  eval::RunSpec replay() const {
    eval::RunSpec spec;
    spec.scenario = scenario;
    spec.localize = false;
    spec.replay_events = events;
    return spec;
  }
};
const Demo& demo() {
  static const Demo d;
  return d;
}

void BM_ReplayDemo(benchmark::State& state) {
  for (auto _ : state) {
    eval::Run run(demo().replay());
    benchmark::DoNotOptimize(run.execute());
  }
}
BENCHMARK(BM_ReplayDemo)->Unit(benchmark::kMillisecond);

void BM_ReplayDemoIntoABag(benchmark::State& state) {
  for (auto _ : state) {
    eval::Run run(demo().replay());
    eval::BagRecorder bag(demo().dir, run, "bench");
    benchmark::DoNotOptimize(run.execute({&bag}));
    bag.close();
  }
  state.counters["bag_MB"] = static_cast<double>(std::filesystem::file_size(demo().dir / "run.mcap")) / 1e6;
}
BENCHMARK(BM_ReplayDemoIntoABag)->Unit(benchmark::kMillisecond);

void BM_ReadDemoBag(benchmark::State& state) {
  {
    eval::Run run(demo().replay());
    eval::BagRecorder bag(demo().dir, run, "bench");
    run.execute({&bag});
    bag.close();
  }
  const std::string path = (demo().dir / "run.mcap").string();
  for (auto _ : state) benchmark::DoNotOptimize(eval::read_bag_input(path, std::nullopt, std::nullopt));
}
BENCHMARK(BM_ReadDemoBag)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cmcl
BENCHMARK_MAIN();
