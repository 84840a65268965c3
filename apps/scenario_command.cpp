#include "cli.hpp"
#include "cmcl/core/output_file.hpp"
#include "commands.hpp"
#include "dispatch.hpp"
#include "cmcl/scenarios/suite_index.hpp"
#include "progress.hpp"

#include "cmcl/eval/experiment.hpp"
#include "cmcl/scenarios/perturb.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/scenario_generator.hpp"
#include "cmcl/sim/simulation.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/world/planner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>

#ifndef CMCL_PAPER_SUITE_DIR
#error "CMCL_PAPER_SUITE_DIR must name the bundled paper suite"
#endif

namespace cmcl::apps {
namespace {

int check(const std::vector<std::string>& argv) {
  Command command("cmcl scenario check FILE",
                  "Validates a scenario file (docs/scenario-format.md) with its map, starts and goals, and prints\n"
                  "one line per robot: start, goals and the planned path length through all goals. The world is\n"
                  "built as a run builds it (clutter, walls, bodies), so what a run refuses, this refuses. Exit 2\n"
                  "with 'error: file:line: key: problem' on the first problem.");
  std::string file;
  command->add_option("FILE", file, "scenario file")->type_name("")->required();
  return command.run(argv, [&] {
    const scenarios::LoadedScenario loaded = scenarios::load_scenario_and_map(file);
    const scenarios::Scenario& s = loaded.scenario;
    sim::check_runnable(s);  // what a run refuses, this refuses
    std::cout << s.file << ": scenario '" << s.name << "' on " << s.environment << ", seed " << s.seed << ", " << s.duration_s << " s at "
              << s.steps_per_second << " steps/s, " << scenarios::particle_count(s) << " particles, " << s.robots.size()
              << (s.robots.size() == 1 ? " robot\n" : " robots\n");
    std::string original;
    for (const auto& [name, member] : localization::kOriginalSwitches) {
      if (s.original.*member) original += (original.empty() ? "" : ", ") + std::string(name);
    }
    if (!original.empty()) std::cout << "  the original implementation's behaviours (docs/original.md): " << original << "\n";
    std::map<double, world::Traversability> spaces;
    for (const scenarios::RobotSpec& robot : s.robots) {
      const double clearance = robot.drive.clearance_m;
      const world::Traversability& space = spaces.try_emplace(clearance, loaded.map.grid, clearance).first->second;
      double length_m = 0.0;
      Eigen::Vector2d from = robot.start.translation();
      for (std::size_t g = 0; g < robot.goals.size(); ++g) {
        const auto path = world::plan_path(space, from, robot.goals[g]);
        if (!path) throw cmcl::InputError(s.file, "robot " + robot.name + ": goals[" + std::to_string(g) + "]", "no path to it");
        length_m += path->length_m;
        from = robot.goals[g];
      }
      std::cout << std::fixed << std::setprecision(3) << "  " << robot.name << ": start (" << robot.start.x << ", " << robot.start.y << ", "
                << robot.start.theta << "), " << robot.goals.size() << (robot.goals.size() == 1 ? " goal" : " goals") << ", path "
                << std::setprecision(2) << length_m << " m, filter " << scenarios::filter_init_name(robot.filter_init) << "\n"
                << std::defaultfloat;
    }
    return 0;
  });
}

/// A value that becomes file names and CSV fields: letters, digits, '_' or '-'.
CLI::Validator name_check() {
  return CLI::Validator(
      [](const std::string& v) { return scenarios::is_name(v) ? std::string() : "expected letters, digits, '_' or '-', got '" + v + "'"; },
      "");
}

int generate(const std::vector<std::string>& argv) {
  Command command("cmcl scenario generate --env E --count N --seed S -o DIR [options]",
                  "Generates scenarios by the paper's procedure (Sec. V-E): A gets a random start and goal and its\n"
                  "shortest path; B a start from which A sees B along that path, and a random goal. Each\n"
                  "candidate is simulated and kept only if A detects B often enough. With --robots N, a team:\n"
                  "each further robot starts in the view of one placed before it, every camera is on, the last\n"
                  "--delocalized K robots are delocalized, and a candidate is kept when every robot arrives and\n"
                  "enough pairs see each other (docs/scenario-format.md, \"Generated teams\"). E is env1, env2,\n"
                  "env3 or a map file. Writes DIR/<name>.yaml for each and DIR/index.yaml listing them.");
  sim::GeneratorConfig config;
  std::string env;
  std::filesystem::path dir;
  command->add_option("--env", env, "environment: env1, env2, env3 or a map path")->type_name("E")->required();
  command->add_option("--count", config.count, "number of scenarios")->type_name("N")->required()->check(CLI::Range(1, 10000));
  command->add_option("--seed", config.seed, "generator seed")->type_name("S")->required()->check(seed_check());
  command.add_output_dir(dir);
  command->add_option("--name", config.name_prefix, "scenario names PREFIX_NN (default: the map's name, other characters as '_')")
      ->type_name("PREFIX")
      ->check(name_check());
  command->add_option("--min-detections", config.min_detections, "keep candidates where A detects B at least K times (default 3)")
      ->type_name("K")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--min-path", config.min_path_m,
                   "each of A's legs at least M metres where 40 tries find one, else the longest found if at least M/2 (default 6)")
      ->type_name("M")
      ->check(CLI::PositiveNumber);
  command->add_option("--b-min-path", config.b_min_path_m, "each of B's legs likewise (default 3)")
      ->type_name("M")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--path-gap", config.b_path_gap_m,
                   "B's start (a team's further starts) at least M metres from the path it is seen from (default 0.7)")
      ->type_name("M")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--goals", config.goals, "goals per robot (default 1)")->type_name("K")->check(CLI::Range(1, 20));
  std::string observer = "tracking";
  command
      ->add_option(
          "--observer", observer,
          "how A's filter starts: tracking (default), global, or minority: its true pose at --true-mode-weight and "
          "--decoys false ones, seeing B from its start before its first correction (docs/scenario-format.md, \"Minority observers\")")
      ->type_name("F")
      ->check(CLI::IsMember({"tracking", "global", "minority"}));
  std::optional<double> true_mode_weight;
  std::optional<int> decoys;
  std::optional<std::string> decoy_layout;
  command
      ->add_option("--true-mode-weight", true_mode_weight,
                   "minority: the prior weight of A's true pose; kept when A's weight within 1 m of it at its first detection of B is "
                   "within 25 % (+0.01) of W")
      ->type_name("W")
      ->check(CLI::Range(0.01, 0.95));
  command->add_option("--decoys", decoys, "minority: false poses of A sharing the rest of its prior (default 3)")
      ->type_name("M")
      ->check(CLI::Range(1, sim::kMaxDecoys));
  command
      ->add_option("--decoy-layout", decoy_layout,
                   "minority: random (anywhere free, default), ring (3-5 m about A) or twins (pairs 1 m apart); every decoy at least 3 m "
                   "from A and from the others")
      ->type_name("L")
      ->check(CLI::IsMember({"random", "ring", "twins"}));
  command
      ->add_option("--duration", config.duration_s,
                   "each scenario lasts S seconds (default: 1.5 times its longest tour at cruise speed, plus 20 s); candidates are "
                   "still checked over their whole tours")
      ->type_name("S")
      ->check(CLI::Range(1.0, 36000.0));
  command->add_option("--max-messages", config.max_messages, "write exchange: {max_messages: K}: each robot sends each other at most K")
      ->type_name("K")
      ->check(CLI::Range(1, 1000000));
  command
      ->add_option("--min-modes", config.min_modes,
                   "keep candidates where A's belief has at least K modes, 5 % of its weight within 1 m of A, when it first sees B (needs "
                   "--observer global)")
      ->type_name("K")
      ->check(CLI::Range(1, 100));
  std::vector<double> start_box;
  command->add_option("--start-box", start_box, "A starts inside this box, m (e.g. one room)")
      ->type_name("XMIN,YMIN,XMAX,YMAX")
      ->delimiter(',')
      ->expected(4);
  command
      ->add_option("--robots", config.robots,
                   "a team of N robots: each starts in the view of one placed before it, every camera on, every robot keeps right")
      ->type_name("N")
      ->check(CLI::Range(2, sim::kMaxTeamRobots));
  std::optional<int> delocalized, min_pairs;
  command->add_option("--delocalized", delocalized, "team: the last K robots are delocalized at their first detection (default N/2)")
      ->type_name("K")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--min-pairs", min_pairs,
                   "team: keep candidates where at least P (observer, target) pairs see each other --min-detections times (default N/2)")
      ->type_name("P")
      ->check(CLI::PositiveNumber);
  command->add_option("--group", config.group, "the scenarios' results group (their environment column in the tables)")
      ->type_name("NAME")
      ->check(name_check());
  return command.run(argv, [&] {
    config.observer_filter = observer == "global" ? scenarios::FilterInit::kGlobal : scenarios::FilterInit::kTracking;
    if (observer == "minority") {
      if (!true_mode_weight) throw cmcl::InputError("minority", "--observer", "give --true-mode-weight W");
      if (config.robots > 0) throw cmcl::InputError("minority", "--observer", "not available for teams");
      if (config.min_modes > 0) throw cmcl::InputError(std::to_string(config.min_modes), "--min-modes", "not with --observer minority");
      config.minority = sim::MinorityObserver{*true_mode_weight, decoys.value_or(3),
                                              decoy_layout == "ring"    ? sim::DecoyLayout::kRing
                                              : decoy_layout == "twins" ? sim::DecoyLayout::kTwins
                                                                        : sim::DecoyLayout::kRandom};
    } else if (true_mode_weight || decoys || decoy_layout) {
      throw cmcl::InputError(observer, "--observer", "--true-mode-weight, --decoys and --decoy-layout are for --observer minority");
    }
    if (config.robots == 0 && (delocalized || min_pairs)) {
      throw cmcl::InputError(delocalized ? std::to_string(*delocalized) : std::to_string(*min_pairs),
                             delocalized ? "--delocalized" : "--min-pairs", "a team option: give --robots N");
    }
    if (config.robots > 0) {
      if (config.min_modes > 0) throw cmcl::InputError(std::to_string(config.min_modes), "--min-modes", "not available for teams");
      config.delocalized = delocalized.value_or(config.robots / 2);
      config.min_pairs = min_pairs.value_or(config.robots / 2);
      if (config.delocalized >= config.robots) {
        throw cmcl::InputError(std::to_string(config.delocalized), "--delocalized",
                               "at most N - 1 = " + std::to_string(config.robots - 1) + ": robot A tracks");
      }
      if (config.min_pairs > config.robots * (config.robots - 1)) {
        throw cmcl::InputError(std::to_string(config.min_pairs), "--min-pairs",
                               "at most N (N - 1) = " + std::to_string(config.robots * (config.robots - 1)));
      }
    }
    if (config.min_modes > 1 && observer != "global") {
      throw cmcl::InputError(std::to_string(config.min_modes), "--min-modes", "a tracking observer holds one mode: give --observer global");
    }
    if (!start_box.empty()) {
      std::string given;
      for (const double v : start_box) given += (given.empty() ? "" : ",") + std::to_string(v);
      // CLI11 reads 1e309 as infinity.
      if (!std::all_of(start_box.begin(), start_box.end(), [](double v) { return std::abs(v) <= 1e5; })) {
        throw cmcl::InputError(given, "--start-box", "expected coordinates within +-1e5 m");
      }
      if (!(start_box[0] < start_box[2] && start_box[1] < start_box[3])) {
        throw cmcl::InputError(given, "--start-box", "expected XMIN < XMAX and YMIN < YMAX");
      }
      config.start_box = std::array<double, 4>{start_box[0], start_box[1], start_box[2], start_box[3]};
    }
    // A map path is written relative to the output folder, so the files keep working beside it.
    config.environment = env;
    const std::string resolved = world::resolve_map_path(env);
    if (resolved == env && !std::filesystem::exists(env)) throw cmcl::InputError(env, "--env", "no such map file");
    const std::string written_env =
        resolved == env ? std::filesystem::relative(std::filesystem::absolute(env), std::filesystem::absolute(dir)).string() : env;

    Progress progress("generate");
    const auto scenarios = sim::generate_scenarios(config, [&](int done, int total) {
      progress.update(done, total, std::to_string(done) + "/" + std::to_string(total) + " scenarios,");
    });
    progress.finish();
    std::string command_line = "cmcl scenario generate";
    for (const auto& a : argv) command_line += " " + a;
    std::vector<std::string> listed;
    for (auto s : scenarios) {
      s.environment = written_env;
      const std::string file = s.name + ".yaml";
      scenarios::save_scenario(s, (dir / file).string());
      listed.push_back(file);
      std::cout << (dir / file).string() << "\n";
    }
    cmcl::write_file(dir / "index.yaml", scenarios::suite_index_yaml({"Generated by: " + command_line}, listed));
    return 0;
  });
}

int perturb(const std::vector<std::string>& argv) {
  Command command("cmcl scenario perturb --profile P SRC -o DST",
                  "Writes a harder copy of every scenario of SRC (paper, a folder of scenario files or an\n"
                  "index.yaml) to DST, in the same relative paths, with DST/index.yaml: the profile's clutter and\n"
                  "walkers in the simulated world and its LiDAR, camera and odometry faults on every robot; starts, goals,\n"
                  "seeds and the filters unchanged (docs/scenario-format.md, \"Perturbed copies\"). Profiles:\n"
                  "realistic, lab.");
  std::string profile_name, src;
  std::filesystem::path dir;
  std::vector<std::string> names;
  for (const auto& p : scenarios::perturb_profiles()) names.push_back(p.name);
  command->add_option("--profile", profile_name, "the conditions: realistic or lab")
      ->type_name("P")
      ->required()
      ->check(CLI::IsMember(names));
  command->add_option("SRC", src, "paper, a folder of scenario files or an index.yaml")->type_name("")->required();
  command.add_output_dir(dir);
  return command.run(argv, [&] {
    const auto profile = *std::find_if(scenarios::perturb_profiles().begin(), scenarios::perturb_profiles().end(),
                                       [&](const auto& p) { return p.name == profile_name; });
    const auto files = eval::suite_files(src, CMCL_PAPER_SUITE_DIR);
    const std::filesystem::path root = src == "paper"                          ? std::filesystem::path(CMCL_PAPER_SUITE_DIR)
                                       : std::filesystem::is_regular_file(src) ? std::filesystem::path(src).parent_path()
                                                                               : std::filesystem::path(src);
    // Every copy is made before the first is written: a bad source leaves DST as it was.
    std::vector<std::pair<std::filesystem::path, scenarios::Scenario>> copies;
    for (const auto& file : files) {
      scenarios::LoadedScenario loaded = scenarios::load_scenario_and_map(file);
      scenarios::Scenario s = scenarios::perturbed(loaded.scenario, profile, loaded.map.grid);
      // As many clutter boxes as fit away from the robots' ways, up to the profile's count.
      const auto map = std::make_shared<const world::Map>(std::move(loaded.map));
      if (!map->vector) s.world.wall_offset_sigma_m = 0.0;  // an occupancy grid has no walls to move
      for (;; --s.world.clutter.count) {
        try {
          const sim::SimWorld fits(s, map);
          break;
        } catch (const cmcl::InputError&) {
          if (s.world.clutter.count == 0) throw;
        }
      }
      copies.emplace_back(std::filesystem::relative(file, root), std::move(s));
    }
    std::vector<std::string> listed;
    for (auto& [relative, s] : copies) {
      const std::filesystem::path out = dir / relative;
      std::filesystem::create_directories(out.parent_path());
      // A map given by path is written relative to the copy's folder.
      if (world::resolve_map_path(s.environment) == s.environment) {
        s.environment =
            std::filesystem::relative(std::filesystem::absolute(s.map_path), std::filesystem::absolute(out.parent_path())).string();
      }
      scenarios::save_scenario(s, out.string());
      listed.push_back(relative.string());
      std::cout << out.string() << ": " << s.world.clutter.count << " clutter boxes, " << s.world.walkers.size() << " walkers\n";
    }
    cmcl::write_file(dir / "index.yaml",
                     scenarios::suite_index_yaml({"Generated by: cmcl scenario perturb --profile " + profile_name + " " + src}, listed));
    return 0;
  });
}

}  // namespace

int scenario_command(const std::vector<std::string>& args) {
  static constexpr Subcommand kSubcommands[] = {
      {"check", "check FILE          validate a scenario file and summarise its robots", check},
      {"generate", "generate --env E --count N --seed S -o DIR   write scenarios by the paper's procedure", generate},
      {"perturb", "perturb --profile P SRC -o DST   write harder copies of a suite (clutter, walkers, faults)", perturb},
  };
  return dispatch({"cmcl scenario", "Scenario files are described in docs/scenario-format.md. Each subcommand has --help.\n", kSubcommands},
                  args);
}

}  // namespace cmcl::apps
