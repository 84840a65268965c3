#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "film_options.hpp"

#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace cmcl::apps {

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
    eval::RunSpec run_spec;
    run_spec.scenario = scenario;
    run_spec.localize = false;
    run_spec.seed = seed_override;
    run_spec.record_log = (dir / "events.log").string();
    const viz::FilmOptions film = film_options(args, scenario.steps_per_second);
    eval::Run run(std::move(run_spec));
    Progress progress("sim " + scenario.name);
    viz::RunPictures pictures(scenario, run.world().map().grid, run.planned_paths(), nullptr, localization::MethodId(), dir, film, false);
    const auto outcome = run.execute({&pictures}, [&](double t, double duration) {
      char detail[64];
      std::snprintf(detail, sizeof detail, "sim %.0f / %.0f s,", t, duration);
      progress.update(t, duration, detail);
    });
    pictures.finish();
    progress.finish();
    eval::write_run_folder(dir, run, outcome, CMCL_REVISION);
    std::cout << eval::sim_json(run, outcome, CMCL_REVISION).dump() << "\n";
    if (film.frames) std::cerr << "wrote " << pictures.frames() << " frames to " << (dir / "frames").string() << "\n";
    if (film.video) std::cerr << "wrote " << pictures.video_path() << " (" << pictures.frames() << " frames)\n";
    return 0;
  });
}

}  // namespace cmcl::apps
