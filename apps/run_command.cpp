#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "film_options.hpp"
#include "progress.hpp"

#include "cmcl/eval/bag_recording.hpp"
#include "cmcl/eval/bag_replay.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <iostream>

namespace cmcl::apps {

int run_command(const std::vector<std::string>& argv) {
  Command command(
      "cmcl run SCENARIO --method M -o DIR [--seed S] [--particles N] [--threads T]\n"
      "                [--from-log LOG] [--bag] [--frames] [--video] [--fps F] [--speed X]\n"
      "       cmcl run --from-bag BAG [--topics TOPICS.yaml --map MAP.yaml] --method M -o DIR [options]",
      "Runs SCENARIO with every robot's particle filter in the loop and writes DIR/<robot>_gt.tum and\n"
      "DIR/<robot>_est.tum (TUM, 10 Hz, same timestamps), DIR/exchanges.csv (every message, scored\n"
      "against the truth: docs/metrics.md, \"Fidelity\"), DIR/events.log and\n"
      "DIR/metrics.json. M is one of:\n" +
          methods_help(true) +
          "It also draws DIR/summary.png (every robot's ground truth and estimate, the detections, the\n"
          "final particles) and DIR/first_detection.png (the moment of the first message sent, with what\n"
          "was sent; for mcl, of the first detection). --frames and --video film the run.\n"
          "With --from-log the sensor data come from a saved event log instead of\n"
          "the simulator, and --seed then seeds the filters only. --bag also writes the run as a ROS 2 bag,\n"
          "DIR/run.mcap with DIR/metadata.yaml (docs/ros.md). --from-bag runs the filters on a bag instead:\n"
          "one that cmcl wrote brings its scenario, map and seed; a recording of other robots needs\n"
          "--topics (which topic is what) and --map (the map the filters use).");
  std::string scenario_file, method;
  std::filesystem::path dir;
  std::uint64_t seed = 0;
  int particles = 0, threads = 1;
  std::string from_log;
  viz::FilmOptions film;
  auto* scenario_option = command->add_option("SCENARIO", scenario_file, "scenario file (not with --from-bag)")->type_name("");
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
  std::string from_bag, topics_file, map_file;
  bool bag = false;
  auto* bag_option =
      command->add_option("--from-bag", from_bag, "run on this ROS 2 bag (.mcap, .db3 or a rosbag2 folder)")->type_name("BAG");
  auto* topics_option = command->add_option("--topics", topics_file, "with --from-bag: the topic map of a recording cmcl did not write")
                            ->type_name("TOPICS.yaml");
  auto* map_option = command->add_option("--map", map_file, "with --topics: the map the filters use")->type_name("MAP.yaml");
  command->add_flag("--bag", bag, "also write DIR/run.mcap and DIR/metadata.yaml, the run as a ROS 2 bag");
  bool save_beliefs = false;
  command->add_flag("--save-beliefs", save_beliefs,
                    "write DIR/beliefs/message_K.csv: the sender's particles each message K was compressed from");
  add_film_options(command, film);
  return command.run(argv, [&] {
    const bool on_bag = bool(*bag_option), has_topics = bool(*topics_option), has_map = bool(*map_option);
    if (on_bag == bool(*scenario_option)) throw UsageError("give either SCENARIO or --from-bag BAG");
    if (on_bag && *log_option) throw UsageError("--from-log and --from-bag exclude each other");
    if (has_topics != has_map || (has_topics && !on_bag)) throw UsageError("--topics and --map go together, with --from-bag");
    eval::RunSpec spec;
    if (*bag_option) {
      // A map the bag carries is kept in DIR/map, where the folder's scenario.yaml names it.
      eval::BagInput input = eval::read_bag_input(from_bag, *topics_option ? std::optional(topics_file) : std::nullopt,
                                                  *map_option ? std::optional(map_file) : std::nullopt, dir / "map");
      spec.scenario = std::move(input.scenario);
      spec.map = std::move(input.map);
      spec.replay_events = std::move(input.events);
      spec.seed = input.seed;
      spec.particles = input.particles;
    } else {
      spec.scenario = scenarios::load_scenario(scenario_file);
    }
    const scenarios::Scenario& scenario = spec.scenario;
    check_film_options(film, scenario.steps_per_second);
    spec.methods = {*localization::MethodId::parse(method)};
    if (*seed_option) spec.seed = seed;
    if (*particles_option) spec.particles = particles;
    spec.threads = threads;
    spec.keep_sender_beliefs = save_beliefs;
    if (*log_option)
      spec.replay_log = from_log;
    else if (!*bag_option)
      spec.record_log = (dir / "events.log").string();
    eval::Run run(std::move(spec));
    std::optional<eval::BagRecorder> recorder;
    if (bag) recorder.emplace(dir, run, CMCL_REVISION);

    Progress progress("run " + scenario.name + " " + method);
    viz::RunPictures pictures(run.world(), run.runner(), run.spec().methods.front(), dir, film, true);
    const auto outcome =
        run.execute(recorder ? std::vector<sim::EventSink*>{&pictures, &*recorder} : std::vector<sim::EventSink*>{&pictures},
                    [&](double t, double duration) { progress.update(t, duration, "sim " + std::to_string(static_cast<int>(t)) + " s,"); })
            .front();
    pictures.finish();
    progress.finish();
    if (recorder) recorder->close();
    eval::write_run_folder(dir, run, outcome, CMCL_REVISION);
    if (recorder) std::cout << "wrote " << (dir / "run.mcap").string() << " and " << (dir / "metadata.yaml").string() << "\n";
    if (film.frames) std::cout << "wrote " << pictures.frames() << " frames to " << (dir / "frames").string() << "\n";
    if (film.video) std::cout << "wrote " << pictures.video_path() << " (" << pictures.frames() << " frames)\n";
    std::cout << "wrote " << (dir / "metrics.json").string() << "\n";
    return 0;
  });
}

}  // namespace cmcl::apps
