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

int run_command(const std::vector<std::string>& argv) {
  Command command(
      "cmcl run SCENARIO --method M -o DIR [--seed S] [--particles N] [--threads T]\n"
      "                [--from-log LOG] [--frames] [--video] [--fps F] [--speed X]",
      "Runs SCENARIO with every robot's particle filter in the loop and writes DIR/<robot>_gt.tum and\n"
      "DIR/<robot>_est.tum (TUM, 10 Hz, same timestamps), DIR/exchanges.csv (every message, scored\n"
      "against the truth: docs/metrics.md, \"Fidelity\"), DIR/events.log and\n"
      "DIR/metrics.json. M is one of:\n" +
          methods_help(true) +
          "It also draws DIR/summary.png (every robot's ground truth and estimate, the detections, the\n"
          "final particles) and DIR/first_detection.png (the moment of the first message sent, with what\n"
          "was sent; for mcl, of the first detection). --frames and --video film the run.\n"
          "With --from-log the sensor data come from a saved event log instead of\n"
          "the simulator, and --seed then seeds the filters only.");
  std::string scenario_file, method;
  std::filesystem::path dir;
  std::uint64_t seed = 0;
  int particles = 0, threads = 1;
  std::string from_log;
  viz::FilmOptions film;
  command->add_option("SCENARIO", scenario_file, "scenario file")->type_name("")->required();
  command->add_option("--method", method, "exchange method")->type_name("M")->required()->check(method_check(true));
  command.add_output_dir(dir);
  auto* seed_option =
      command->add_option("--seed", seed, "run seed (default: the scenario's, or the log's)")->type_name("S")->check(seed_check());
  auto* particles_option = command->add_option("--particles", particles, "particles per filter (default: 10000, 2000 in env3)")
                               ->type_name("N")
                               ->check(CLI::Range(1, 10000000));
  command->add_option("--threads", threads, "weighting threads per filter (default 1; results do not depend on it)")
      ->type_name("T")
      ->check(CLI::Range(1, 256));
  auto* log_option = command->add_option("--from-log", from_log, "replay this event log instead of simulating")->type_name("LOG");
  bool save_beliefs = false;
  command->add_flag("--save-beliefs", save_beliefs,
                    "write DIR/beliefs/message_K.csv: the sender's particles each message K was compressed from");
  add_film_options(command, film);
  return command.run(argv, [&] {
    const scenarios::Scenario scenario = scenarios::load_scenario(scenario_file);
    check_film_options(film, scenario.steps_per_second);
    eval::RunSpec spec;
    spec.scenario = scenario;
    spec.methods = {*localization::MethodId::parse(method)};
    if (*seed_option) spec.seed = seed;
    if (*particles_option) spec.particles = particles;
    spec.threads = threads;
    spec.keep_sender_beliefs = save_beliefs;
    if (*log_option)
      spec.replay_log = from_log;
    else
      spec.record_log = (dir / "events.log").string();
    eval::Run run(std::move(spec));

    Progress progress("run " + scenario.name + " " + method);
    viz::RunPictures pictures(run.world(), run.runner(), run.spec().methods.front(), dir, film, true);
    const auto outcome =
        run.execute({&pictures},
                    [&](double t, double duration) { progress.update(t, duration, "sim " + std::to_string(static_cast<int>(t)) + " s,"); })
            .front();
    pictures.finish();
    progress.finish();
    eval::write_run_folder(dir, run, outcome, CMCL_REVISION);
    if (film.frames) std::cout << "wrote " << pictures.frames() << " frames to " << (dir / "frames").string() << "\n";
    if (film.video) std::cout << "wrote " << pictures.video_path() << " (" << pictures.frames() << " frames)\n";
    std::cout << "wrote " << (dir / "metrics.json").string() << "\n";
    return 0;
  });
}

}  // namespace cmcl::apps
