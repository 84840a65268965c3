#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "film_options.hpp"

#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <fstream>
#include <iostream>

namespace cmcl::apps {

int run_command(const std::vector<std::string>& argv) {
  CommandSpec spec{"cmcl run SCENARIO --method M -o DIR [--seed S] [--particles N] [--threads T]\n"
                   "                [--from-log LOG] [--frames] [--video] [--fps F] [--speed X]",
                   "Runs SCENARIO with every robot's particle filter in the loop and writes DIR/<robot>_gt.tum and\n"
                   "DIR/<robot>_est.tum (TUM, 10 Hz, same timestamps), DIR/exchanges.csv, DIR/events.log and\n"
                   "DIR/metrics.json. M is one of:\n" + methods_help(true) +
                   "It also draws DIR/summary.png (every robot's ground truth and estimate, the detections, the\n"
                   "final particles) and DIR/first_detection.png (the moment of the first message sent, with what\n"
                   "was sent; for mcl, of the first detection). --frames and --video film the run.\n"
                   "With --from-log the sensor data come from a saved event log instead of\n"
                   "the simulator, and --seed then seeds the filters only.",
                   {"SCENARIO"},
                   {{"--method", "M", "exchange method (required)"},
                    {"-o", "DIR", "output folder (required)"},
                    {"--output", "DIR", "same as -o"},
                    {"--seed", "S", "run seed (default: the scenario's, or the log's)"},
                    {"--particles", "N", "particles per filter (default: 10000, 2000 in env3)"},
                    {"--threads", "T", "weighting threads per filter (default 1; results do not depend on it)"},
                    {"--from-log", "LOG", "replay this event log instead of simulating"}}};
  for (auto& o : film_option_specs()) spec.options.push_back(std::move(o));
  return run_command(spec, with_short_output_option(argv), [](const Args& args) {
    const auto method = args.value("--method");
    if (!method) throw UsageError("missing --method M");
    const auto exchange_method = localization::MethodId::parse(*method);
    if (!exchange_method) throw UsageError("--method: expected one of " + localization::method_names() + ", got '" + *method + "'");
    const auto particles_option = args.integer("--particles");
    if (particles_option && (*particles_option < 1 || *particles_option > 10000000)) throw UsageError("--particles: expected 1 to 10000000");
    const auto threads = args.integer("--threads").value_or(1);
    if (threads < 1 || threads > 256) throw UsageError("--threads: expected 1 to 256");
    const auto dir = prepare_output_dir(args);
    const scenarios::Scenario scenario = scenarios::load_scenario(args.positional(0));
    eval::RunSpec run_spec;
    run_spec.scenario = scenario;
    run_spec.method = *exchange_method;
    run_spec.seed = args.seed("--seed");
    if (particles_option) run_spec.particles = static_cast<int>(*particles_option);
    run_spec.threads = static_cast<int>(threads);
    run_spec.replay_log = args.value("--from-log");
    if (!run_spec.replay_log) run_spec.record_log = (dir / "events.log").string();
    const viz::FilmOptions film = film_options(args, scenario.steps_per_second);
    eval::Run run(std::move(run_spec));

    Progress progress("run " + scenario.name + " " + *method);
    viz::RunPictures pictures(scenario, run.world().map().grid, run.planned_paths(), run.runner(), *exchange_method, dir, film, true);
    const auto outcome = run.execute({&pictures}, [&](double t, double duration) {
      progress.update(t, duration, "sim " + std::to_string(static_cast<int>(t)) + " s,");
    });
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
