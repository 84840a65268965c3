#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "progress.hpp"
#include "run_scene.hpp"

#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/world/map_error.hpp"
#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/recorder.hpp"
#include "cmcl/sim/simulation.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace cmcl::apps {
namespace {

/// Reports simulated time on a progress line.
class SimProgress final : public sim::EventSink {
 public:
  SimProgress(Progress& progress, double duration_s, int steps_per_second)
      : progress_(progress), duration_s_(duration_s), steps_per_second_(steps_per_second) {}
  void on_step_end(std::int64_t step) override {
    if (step % steps_per_second_ != 0) return;
    const double t = static_cast<double>(step) / steps_per_second_;
    char detail[64];
    std::snprintf(detail, sizeof detail, "sim %.0f / %.0f s,", t, duration_s_);
    progress_.update(t, duration_s_, detail);
  }

 private:
  Progress& progress_;
  double duration_s_;
  int steps_per_second_;
};

}  // namespace

int sim_command(const std::vector<std::string>& argv) {
  CommandSpec spec{"cmcl sim SCENARIO -o DIR [--seed S] [--frames] [--video] [--fps F] [--speed X]",
                   "Simulates SCENARIO without localization and writes DIR/<robot>_gt.tum (TUM, 10 Hz),\n"
                   "DIR/detections.csv, DIR/events.log (the replayable event stream), DIR/sim.json and\n"
                   "DIR/summary.png (every robot's ground truth and the detections). --frames and --video film\n"
                   "the run: robots, planned paths, LiDAR beams, camera fields of view, detections.",
                   {"SCENARIO"},
                   {{"-o", "DIR", "output folder (required)"},
                    {"--output", "DIR", "same as -o"},
                    {"--seed", "S", "run seed (default: the scenario's)"}}};
  for (auto& o : film_option_specs()) spec.options.push_back(std::move(o));
  return run_command(spec, with_short_output_option(argv), [](const Args& args) {
    const auto seed_override = args.seed("--seed");
    const auto dir = prepare_output_dir(args);
    const scenarios::Scenario scenario = scenarios::load_scenario(args.positional(0));
    const std::uint64_t seed = seed_override.value_or(scenario.seed);
    const FilmOptions film = film_options(args, scenario.steps_per_second);
    const sim::SimWorld world(scenario);
    sim::Simulation simulation(world, seed);

    std::vector<std::string> names;
    for (const auto& r : scenario.robots) names.push_back(r.name);
    sim::GroundTruthRecorder recorder(names.size(), scenario.steps_per_second);
    sim::EventLogWriter log((dir / "events.log").string(),
                            {1, static_cast<std::uint32_t>(scenario.steps_per_second), seed, names});
    Progress progress("sim " + scenario.name);
    SimProgress reporter(progress, scenario.duration_s, scenario.steps_per_second);
    RunPictures pictures(scenario, world.map().grid, planned_paths(simulation), nullptr, localization::MethodId(), dir, film, false);
    sim::FanOut sinks({&recorder, &log, &reporter, &pictures});
    simulation.run(sinks);
    log.close();
    pictures.finish();
    progress.finish();
    const double wall_s = progress.elapsed_s();

    for (std::size_t i = 0; i < names.size(); ++i) {
      sim::write_tum((dir / (names[i] + "_gt.tum")).string(), recorder.trajectory(static_cast<int>(i)));
    }
    sim::write_detections_csv((dir / "detections.csv").string(), recorder.detections(), names);
    JsonWriter j;
    j.begin_object();
    j.key("scenario").string(scenario.name);
    j.key("seed").unsigned_integer(seed);
    j.key("sim_time_s").number(simulation.time_s());
    j.key("wall_time_s").number(wall_s);
    j.key("real_time_factor").number(wall_s > 0 ? simulation.time_s() / wall_s : 0.0);
    j.key("detections").unsigned_integer(recorder.detections().size());
    j.key("revision").string(CMCL_REVISION);
    j.end_object();
    std::ofstream((dir / "sim.json").string()) << j.str() << "\n";
    std::cout << j.str() << "\n";
    if (film.frames) std::cerr << "wrote " << pictures.frames() << " frames to " << (dir / "frames").string() << "\n";
    if (film.video) std::cerr << "wrote " << pictures.video_path() << " (" << pictures.frames() << " frames)\n";
    return 0;
  });
}

}  // namespace cmcl::apps
