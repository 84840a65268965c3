#include "run_binary.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

TEST(MapCommand, HelpForEverySubcommand) {
  for (const char* sub : {"map info", "map export", "map plan"}) {
    const auto r = run_cmcl(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("usage: cmcl " + std::string(sub)), std::string::npos) << r.out;
  }
  EXPECT_EQ(run_cmcl("--help").exit_code, 0);
  EXPECT_EQ(run_cmcl("map --help").exit_code, 0);
}

TEST(MapCommand, InfoJsonHasTheContractKeys) {
  const auto r = run_cmcl("map info env3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 400);
  EXPECT_EQ(j["height"], 400);
  EXPECT_EQ(j["resolution"], 0.05);
  EXPECT_EQ(j["origin"], nlohmann::json::parse("[-10, -10, 0]"));
  EXPECT_NEAR(j["free_area_m2"].get<double>(), 139.03, 0.01);
  EXPECT_EQ(j["free_cells"].get<std::size_t>() + j["occupied_cells"].get<std::size_t>() + j["unknown_cells"].get<std::size_t>() +
                j["other_cells"].get<std::size_t>(),
            400u * 400u);
}

TEST(MapCommand, ExportThenInfoKeepsTheCellCounts) {
  testing::TempDir dir;
  const auto exported = run_cmcl("map export env1 -o " + dir.file("env1.yaml"));
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("env1.pgm")));
  const auto a = run_cmcl("map info env1 --json");
  const auto b = run_cmcl("map info " + dir.file("env1.yaml") + " --json");
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (const char* key : {"free_area_m2", "free_cells", "occupied_cells", "unknown_cells", "other_cells"})
    EXPECT_EQ(ja[key], jb[key]) << key;
}

TEST(MapCommand, PlanFindsAPathOrExitsOne) {
  const auto ok = run_cmcl("map plan env1 --from -13,-7 --to 10,7 --json");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto plan = nlohmann::json::parse(ok.out);
  EXPECT_GT(plan["length_m"].get<double>(), std::hypot(23.0, 14.0) - 1e-9);
  EXPECT_GE(plan["waypoints"].size(), 2u);
  // Env3's rooms have no doors between them.
  const auto none = run_cmcl("map plan env3 --from 5,5 --to 5,-5");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no path"), std::string::npos);
  const auto wall = run_cmcl("map plan env1 --from -100,0 --to 12,8");
  EXPECT_EQ(wall.exit_code, 1);
}

TEST(MapCommand, BadUsageExitsTwo) {
  EXPECT_EQ(run_cmcl("map info").exit_code, 2);
  EXPECT_EQ(run_cmcl("map info env1 --bogus").exit_code, 2);
  EXPECT_EQ(run_cmcl("map plan env1 --from 1 --to 2,3").exit_code, 2);
  EXPECT_EQ(run_cmcl("map export env1").exit_code, 2);
  EXPECT_EQ(run_cmcl("nonsense").exit_code, 2);
  EXPECT_EQ(run_cmcl("map info /no/such/map.yaml").exit_code, 2);
}

TEST(MapCommand, InvalidCorpusExitsTwoWithOneLine) {
  const std::filesystem::path dir = std::filesystem::path(CMCL_TEST_DATA_DIR) / "maps" / "invalid";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const auto r = run_cmcl("map info " + entry.path().string());
    EXPECT_EQ(r.exit_code, 2) << entry.path();
    EXPECT_EQ(r.err.rfind("error: " + entry.path().string(), 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace cmcl::apps
