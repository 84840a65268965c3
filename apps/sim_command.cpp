#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "film_options.hpp"
#include "progress.hpp"

#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <iostream>

namespace cmcl::apps {

int sim_command(const std::vector<std::string>& argv) {
  Command command("cmcl sim SCENARIO -o DIR [--seed S] [--frames] [--video] [--fps F] [--speed X]",
                  "Simulates SCENARIO without localization and writes DIR/<robot>_gt.tum (TUM, 10 Hz),\n"
                  "DIR/detections.csv, DIR/events.log (the replayable event stream), DIR/sim.json and\n"
                  "DIR/summary.png (every robot's ground truth and the detections). --frames and --video film\n"
                  "the run: robots, planned paths, LiDAR beams, camera fields of view, detections.");
  std::string scenario_file;
  std::filesystem::path dir;
  std::uint64_t seed = 0;
  viz::FilmOptions film;
  command->add_option("SCENARIO", scenario_file, "scenario file")->type_name("")->required();
  command.add_output_dir(dir);
  auto* seed_option = command->add_option("--seed", seed, "run seed (default: the scenario's)")->type_name("S")->check(seed_check());
  add_film_options(command, film);
  return command.run(argv, [&] {
    const scenarios::Scenario scenario = scenarios::load_scenario(scenario_file);
    check_film_options(film, scenario.steps_per_second);
    eval::RunSpec spec;
    spec.scenario = scenario;
    spec.localize = false;
    if (*seed_option) spec.seed = seed;
    spec.record_log = (dir / "events.log").string();
    eval::Run run(std::move(spec));
    Progress progress("sim " + scenario.name);
    viz::RunPictures pictures(run.world(), nullptr, localization::MethodId(), dir, film, false);
    const auto outcome = run.execute({&pictures},
                                     [&](double t, double duration) {
                                       char detail[64];
                                       std::snprintf(detail, sizeof detail, "sim %.0f / %.0f s,", t, duration);
                                       progress.update(t, duration, detail);
                                     })
                             .front();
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
