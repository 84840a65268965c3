#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "progress.hpp"
#include "run_scene.hpp"

#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/metrics.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/simulation.hpp"
#include "cmcl/world/map_error.hpp"

#include <fstream>
#include <iostream>

namespace cmcl::apps {
namespace {

void write_exchanges(const std::filesystem::path& path, const scenarios::Scenario& scenario, const std::string& method,
                     const sim::LocalizationRunner& runner) {
  std::ofstream out(path);
  out << "time_s,sender,receiver,method,bytes,delivered_s,compress_ms,fuse_ms\n";
  char line[256];
  for (const auto& e : runner.exchanges()) {
    const std::string delivered = e.delivered_s ? std::to_string(*e.delivered_s) : std::string("lost");
    std::snprintf(line, sizeof line, "%.3f,%s,%s,%s,%zu,%s,%.3f,%.3f\n", e.sent_s, scenario.robots[static_cast<std::size_t>(e.sender)].name.c_str(),
                  scenario.robots[static_cast<std::size_t>(e.receiver)].name.c_str(), method.c_str(), e.bytes, delivered.c_str(),
                  e.compress_ms, e.fuse_ms);
    out << line;
  }
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

void write_metrics(const std::filesystem::path& path, const scenarios::Scenario& scenario, const std::string& method,
                   std::uint64_t seed, int particles, double wall_s, const sim::LocalizationRunner& runner) {
  JsonWriter j;
  j.begin_object();
  j.key("scenario").string(scenario.name);
  j.key("method").string(method);
  j.key("seed").unsigned_integer(seed);
  j.key("particles").integer(particles);
  j.key("revision").string(CMCL_REVISION);
  j.key("wall_time_s").number(wall_s);
  j.key("robots").begin_object();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const int r = static_cast<int>(i);
    // t0: arrival of the robot's first message (paper Sec. VI-A); from the start for a robot that never gets one.
    const double t0 = runner.first_message_s(r).value_or(0.0);
    const auto m = eval::compute_metrics(eval::run_samples(runner, r), t0);
    std::size_t received = 0, received_bytes = 0, sent = 0, sent_bytes = 0;
    for (const auto& e : runner.exchanges()) {
      if (e.receiver == r && e.delivered_s) ++received, received_bytes += e.bytes;
      if (e.sender == r) ++sent, sent_bytes += e.bytes;
    }
    const auto optional = [&](const std::optional<double>& v) -> JsonWriter& { return v ? j.number(*v) : j.null(); };
    j.key(scenario.robots[i].name).begin_object();
    j.key("received_message").boolean(runner.first_message_s(r).has_value());
    j.key("success").boolean(m.success);
    j.key("t0_s").number(m.t0_s);
    j.key("convergence_time_s");
    optional(m.convergence_s);
    j.key("ate_position_m");
    optional(m.ate_position_m);
    j.key("ate_heading_rad");
    optional(m.ate_heading_rad);
    j.key("final_position_error_m").number(m.final_position_error_m);
    j.key("final_heading_error_rad").number(m.final_heading_error_rad);
    j.key("mean_position_error_m").number(m.mean_position_error_m);
    j.key("mean_heading_error_rad").number(m.mean_heading_error_rad);
    j.key("exchanges").unsigned_integer(received);
    j.key("bytes_total").unsigned_integer(received_bytes);
    j.key("exchanges_sent").unsigned_integer(sent);
    j.key("bytes_sent").unsigned_integer(sent_bytes);
    j.key("delocalized_at_s");
    runner.delocalized_at_s(r) >= 0.0 ? j.number(runner.delocalized_at_s(r)) : j.null();
    j.end_object();
  }
  j.end_object();
  j.end_object();
  std::ofstream out(path);
  out << j.str() << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

}  // namespace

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
    std::optional<sim::EventLogReader> log;
    if (const auto path = args.value("--from-log")) {
      try {
        log.emplace(*path);
      } catch (const sim::LogError& e) {
        throw world::InputError(*path, "--from-log", e.what());
      }
      if (log->header().robot_names.size() != scenario.robots.size()) {
        throw world::InputError(*path, "--from-log", "the log has " + std::to_string(log->header().robot_names.size()) +
                                                         " robots, the scenario " + std::to_string(scenario.robots.size()));
      }
    }
    const std::uint64_t seed = args.seed("--seed").value_or(log ? log->header().seed : scenario.seed);
    const int particles = particles_option ? static_cast<int>(*particles_option) : scenarios::particle_count(scenario);
    const FilmOptions film = film_options(args, scenario.steps_per_second);

    const sim::SimWorld world(scenario);
    const auto map = sim::make_localization_map(world.map().grid);
    sim::RunnerConfig config;
    config.filter.particles = particles;
    config.filter.threads = static_cast<int>(threads);
    config.method = *exchange_method;
    sim::LocalizationRunner runner(scenario, map, config, seed);

    Progress progress("run " + scenario.name + " " + *method);
    std::optional<RunPictures> pictures;
    if (log) {
      pictures.emplace(scenario, world.map().grid, planned_paths(world), &runner, *exchange_method, dir, film, true);
      sim::FanOut sinks({&runner, &*pictures});
      log->replay(sinks);
    } else {
      std::vector<std::string> names;
      for (const auto& r : scenario.robots) names.push_back(r.name);
      sim::EventLogWriter writer((dir / "events.log").string(), {1, static_cast<std::uint32_t>(scenario.steps_per_second), seed, names});
      sim::Simulation simulation(world, seed);
      pictures.emplace(scenario, world.map().grid, planned_paths(simulation), &runner, *exchange_method, dir, film, true);
      sim::FanOut sinks({&runner, &writer, &*pictures});
      simulation.start(sinks);
      while (simulation.step(sinks)) {
        if (simulation.current_step() % scenario.steps_per_second == 0) {
          progress.update(simulation.time_s(), scenario.duration_s, "sim " + std::to_string(static_cast<int>(simulation.time_s())) + " s,");
        }
      }
      writer.close();
    }
    pictures->finish();
    progress.finish();

    for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
      const int r = static_cast<int>(i);
      sim::write_tum((dir / (scenario.robots[i].name + "_gt.tum")).string(), runner.ground_truth(r));
      sim::write_tum((dir / (scenario.robots[i].name + "_est.tum")).string(), runner.estimates(r));
    }
    write_exchanges(dir / "exchanges.csv", scenario, *method, runner);
    write_metrics(dir / "metrics.json", scenario, *method, seed, particles, progress.elapsed_s(), runner);
    if (film.frames) std::cout << "wrote " << pictures->frames() << " frames to " << (dir / "frames").string() << "\n";
    if (film.video) std::cout << "wrote " << pictures->video_path() << " (" << pictures->frames() << " frames)\n";
    std::cout << "wrote " << (dir / "metrics.json").string() << "\n";
    return 0;
  });
}

}  // namespace cmcl::apps
