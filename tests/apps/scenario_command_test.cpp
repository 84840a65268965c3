#include "cmcl/scenarios/scenario_io.hpp"
#include "run_binary.hpp"
#include "temp_dir.hpp"

#include "invalid_corpus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

const std::filesystem::path kScenarios = std::filesystem::path(CMCL_TEST_DATA_DIR) / "scenarios";

TEST(ScenarioCommand, HelpExitsZeroAndListsTheSubcommands) {
  const auto r = run_cmcl("scenario --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("check"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("generate"), std::string::npos) << r.out;
  const auto check = run_cmcl("scenario check --help");
  EXPECT_EQ(check.exit_code, 0);
  EXPECT_NE(check.out.find("usage: cmcl scenario check FILE"), std::string::npos) << check.out;
  EXPECT_NE(run_cmcl("--help").out.find("scenario"), std::string::npos);
}

TEST(ScenarioCommand, BadUsageExitsTwo) {
  EXPECT_EQ(run_cmcl("scenario").exit_code, 2);
  EXPECT_EQ(run_cmcl("scenario bogus").exit_code, 2);
  EXPECT_EQ(run_cmcl("scenario check").exit_code, 2);
  const std::string file = (kScenarios / "valid" / "minimal_env3.yaml").string();
  EXPECT_EQ(run_cmcl("scenario check " + file + " " + file).exit_code, 2);
  EXPECT_EQ(run_cmcl("scenario check " + file + " --bogus").exit_code, 2);
  const auto missing = run_cmcl("scenario check /no/such/scenario.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "error: /no/such/scenario.yaml: cannot open file\n");
}

TEST(ScenarioCommand, ValidFileSummarisesEveryRobot) {
  const std::string file = (kScenarios / "valid" / "env1_two_robots.yaml").string();
  const auto r = run_cmcl("scenario check " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3) << r.out;  // the scenario, then one line per robot
  EXPECT_NE(r.out.find("scenario 'env1-pair' on env1, seed 42"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5000 particles, 2 robots"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  A: start (-12.000, 3.500, 1.571), 2 goals, path "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  B_2: start (-13.000, -7.000, -3.000), 1 goal, path "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" m, filter delocalized\n"), std::string::npos) << r.out;
}

TEST(ScenarioCommand, PathLengthIsAtLeastTheStraightLine) {
  // own_map.yaml: (1, 1) -> (5, 1) -> (1.5, 3.2) through the door of the wall at x = 3.
  const auto r = run_cmcl("scenario check " + (kScenarios / "valid" / "own_map.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.out.find("path ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double length_m = std::stod(r.out.substr(at + 5));
  EXPECT_GT(length_m, 4.0 + std::hypot(3.5, 2.2) + 1.0);  // the wall forces a detour up to the door
  EXPECT_LT(length_m, 15.0);
}

TEST(ScenarioCommand, InvalidCorpusExitsTwoWithTheMessageOnOneLine) {
  int cases = 0;
  for (const auto& [path, expected] : testing::invalid_corpus(kScenarios / "invalid")) {
    const auto r = run_cmcl("scenario check " + path.string());
    SCOPED_TRACE(path.filename().string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("error: " + path.string() + ":", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    ++cases;
  }
  EXPECT_GE(cases, 30);
}

/// The realistic copy of a folder (one scenario by path to its own map, two on bundled maps): same
/// starts, goals and seeds, clutter and faults added, every copy valid, the map path still found.
TEST(ScenarioCommand, GenerateWritesTeamsAndRejectsTeamOptionsItCannotMeet) {
  testing::TempDir out;
  const std::string dir = " -o " + out.path().string();
  const auto r = run_cmcl("scenario generate --env env1 --robots 4 --count 1 --seed 3 --name team" + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto team = scenarios::load_scenario(out.file("team_00.yaml"));
  ASSERT_EQ(team.robots.size(), 4u);
  EXPECT_EQ(team.robots[1].filter_init, scenarios::FilterInit::kTracking);  // the default: the last half delocalized
  EXPECT_EQ(team.robots[2].filter_init, scenarios::FilterInit::kDelocalized);
  for (const auto& [args, key] : std::vector<std::pair<std::string, std::string>>{
           {"--delocalized 1", "--delocalized"},
           {"--robots 4 --delocalized 4", "--delocalized"},
           {"--robots 4 --min-pairs 13", "--min-pairs"},
           {"--robots 4 --min-modes 2 --observer global", "--min-modes"},
           {"--robots 17", "--robots"},
           {"--robots 1", "--robots"},
           {"--observer minority", "--true-mode-weight"},
           {"--true-mode-weight 0.1", "--observer"},
           {"--observer minority --true-mode-weight 0.1 --robots 4", "--observer"},
           {"--observer minority --true-mode-weight 1.5", "--true-mode-weight"},
           {"--observer minority --true-mode-weight 0.1 --decoys 13", "--decoys"},
           {"--observer minority --true-mode-weight 0.1 --decoy-layout grid", "--decoy-layout"}}) {
    const auto bad = run_cmcl("scenario generate --env env1 --count 1 --seed 3 " + args + dir);
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_NE(bad.err.find(key), std::string::npos) << args << ": " << bad.err;
  }
}

TEST(ScenarioCommand, PerturbWritesHarderCopiesThatLoad) {
  testing::TempDir src, out;
  std::filesystem::copy(kScenarios / "valid", src.path(), std::filesystem::copy_options::recursive);
  std::ofstream(src.file("index.yaml")) << "scenarios:\n  - env1_two_robots.yaml\n  - minimal_env3.yaml\n  - own_map.yaml\n";
  const auto r = run_cmcl("scenario perturb --profile realistic " + src.file("index.yaml") + " -o " + out.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream index(out.file("index.yaml"));
  std::string line;
  int copies = 0;
  while (std::getline(index, line)) {
    if (line.rfind("  - ", 0) != 0) continue;
    const std::string relative = line.substr(4);
    const auto original = scenarios::load_scenario(src.file(relative));
    const auto copy = scenarios::load_scenario(out.file(relative));
    EXPECT_EQ(copy.seed, original.seed) << relative;
    EXPECT_EQ(copy.map_path.empty(), false);
    EXPECT_TRUE(std::filesystem::equivalent(copy.map_path, original.map_path)) << relative;
    ASSERT_EQ(copy.robots.size(), original.robots.size());
    EXPECT_EQ(copy.robots[0].goals, original.robots[0].goals);
    EXPECT_GT(copy.world.clutter.count, 0) << relative;
    EXPECT_EQ(copy.world.walkers.size(), 2u) << relative;
    EXPECT_EQ(copy.world.wall_offset_sigma_m, 0.02) << relative;  // every map here is a cmcl-world
    EXPECT_EQ(copy.robots[0].lidar.faults.dropout_probability, 0.02);
    EXPECT_EQ(copy.robots[0].camera.faults.miss_probability, 0.1);
    EXPECT_EQ(copy.robots[0].odometry.faults.scale_error, (std::array<double, 3>{0.02, -0.02, 0.03}));
    ++copies;
  }
  EXPECT_EQ(copies, 3);
  EXPECT_EQ(run_cmcl("scenario perturb --profile gentle " + src.file("index.yaml") + " -o " + out.path().string()).exit_code, 2);
}

/// The bundled Env3 (real) suite: 17 valid runs in Env3's west room, built as the lab was.
TEST(ScenarioCommand, TheEnv3RealSuiteHasSeventeenLabRuns) {
  const std::filesystem::path suite = std::filesystem::path(CMCL_SOURCE_DIR) / "scenarios/suites/env3_real";
  int runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(suite)) {
    if (entry.path().filename() == "index.yaml") continue;
    const auto r = run_cmcl("scenario check " + entry.path().string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto s = scenarios::load_scenario(entry.path().string());
    EXPECT_EQ(s.group, "env3_real");
    EXPECT_EQ(s.environment, "env3");
    EXPECT_GT(s.world.clutter.count, 0);
    EXPECT_EQ(s.world.wall_offset_sigma_m, 0.03);
    EXPECT_EQ(s.robots[0].filter_init, scenarios::FilterInit::kTracking);
    EXPECT_EQ(s.robots[1].filter_init, scenarios::FilterInit::kDelocalized);
    for (const auto& robot : s.robots) {
      ASSERT_EQ(robot.lidar.faults.blocked_sectors.size(), 1u);  // 60 degrees of 360: the paper's 300-degree LiDAR
      const auto& sector = robot.lidar.faults.blocked_sectors[0];
      EXPECT_EQ(std::fmod(sector.to_deg - sector.from_deg + 360.0, 360.0), 60.0);
    }
    ++runs;
  }
  EXPECT_EQ(runs, 17);
}

}  // namespace
}  // namespace cmcl::apps
