// What an evaluation refuses before it writes anything (docs/reliability.md, "Limits" and
// "Output folders"): suites whose evaluations would overwrite each other, settings that would
// carry raw text into labels and tables, links in the output folder.

#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

const std::string kSuite = std::string(CMCL_TEST_DATA_DIR) + "/scenarios/valid";

/// An index in `dir` listing the given scenarios of tests/data/scenarios/valid.
std::string index_of(const testing::TempDir& dir, std::initializer_list<const char*> files) {
  std::ofstream out(dir.file("index.yaml"));
  out << "scenarios:\n";
  for (const char* f : files) out << "  - " << kSuite << "/" << f << "\n";
  return dir.file("index.yaml");
}

TEST(OutputFolderSafety, EvaluationsThatWouldOverwriteEachOtherAreRefused) {
  testing::TempDir out;
  // Every scenario of the folder given one name: one file for all.
  const std::string two = index_of(out, {"minimal_env3.yaml", "env1_two_robots.yaml"});
  const auto same_name = run_cmcl("eval --suite " + two + " --methods mcl --repeats 1 --set name=x -o " + out.file("a"));
  EXPECT_EQ(same_name.exit_code, 2);
  EXPECT_NE(same_name.err.find("is also the name of"), std::string::npos) << same_name.err;
  EXPECT_FALSE(std::filesystem::exists(out.path() / "a"));  // a refused evaluation leaves no folder
  // An index that lists a file twice.
  std::ofstream(out.file("index.yaml")) << "scenarios:\n  - " << kSuite << "/minimal_env3.yaml\n  - " << kSuite << "/./minimal_env3.yaml\n";
  const auto twice = run_cmcl("eval --suite " + out.file("index.yaml") + " --methods mcl --repeats 1 -o " + out.file("b"));
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("listed twice"), std::string::npos) << twice.err;
  // A scenario file where an index is expected.
  const auto scenario = run_cmcl("eval --suite " + kSuite + "/minimal_env3.yaml --methods mcl -o " + out.file("c"));
  EXPECT_EQ(scenario.exit_code, 2);
  EXPECT_NE(scenario.err.find("this is a scenario file"), std::string::npos) << scenario.err;
}

TEST(OutputFolderSafety, SettingsWithRawTextAreRefusedBeforeAnythingRuns) {
  testing::TempDir out;
  const std::string eval = "eval --suite " + index_of(out, {"minimal_env3.yaml"}) + " --methods mcl --repeats 1 -o " + out.file("e") + " ";
  const struct {
    std::string option;
    const char* expected;
  } cases[] = {{"--set 'particles=100 #,x'", "holds a YAML comment"},
               {"--set \"$(printf 'particles=1\\n00')\"", "control character"},
               {"--set 'particles=&a 100'", "anchors"},
               {"--set 'world.clutter.count=1' --set 'world={clutter: {count: 2}}'", "overlaps"},
               {"--set 'robots[0].lidar.beams=90' --sweep 'robots[*].lidar.beams=180,360'", "overlaps"}};
  for (const auto& c : cases) {
    const auto r = run_cmcl(eval + c.option);
    EXPECT_EQ(r.exit_code, 2) << c.option << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.option << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out.path() / "e" / "evaluations"));
}

TEST(OutputFolderSafety, PlansBeyondTheLimitsAreRefusedUpFront) {
  testing::TempDir out;
  std::string values;
  for (int v = 1; v <= 400; ++v) values += (v > 1 ? "," : "") + std::to_string(v);
  const auto grid = run_cmcl("eval --suite paper --sweep budget=" + values + " --sweep particles=" + values + " -o " + out.file("a"));
  EXPECT_EQ(grid.exit_code, 2);
  EXPECT_NE(grid.err.find("the sweeps make 160000 points"), std::string::npos) << grid.err;
  const auto many = run_cmcl("eval --suite paper --sweep budget=" + values + " -o " + out.file("b"));
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_NE(many.err.find("plan about 304000 evaluations"), std::string::npos) << many.err;
  EXPECT_FALSE(std::filesystem::exists(out.path() / "b" / "evaluations"));
}

TEST(OutputFolderSafety, LinksInTheOutputFolderAreNeverWrittenThrough) {
  testing::TempDir out;
  const std::string elsewhere = out.file("elsewhere");
  std::filesystem::create_directories(elsewhere);
  std::ofstream(elsewhere + "/precious") << "keep me\n";
  const std::string eval = "eval --suite " + index_of(out, {"minimal_env3.yaml"}) + " --methods mcl --repeats 1 --quick -o ";
  // A linked lock: its target is not truncated.
  std::filesystem::create_directories(out.path() / "lock");
  std::filesystem::create_symlink(elsewhere + "/precious", out.path() / "lock" / ".lock");
  EXPECT_EQ(run_cmcl(eval + out.file("lock")).exit_code, 2);
  EXPECT_EQ(testing::file_bytes(elsewhere + "/precious"), "keep me\n");
  // Linked evaluations/ and logs/: nothing is written there.
  for (const char* sub : {"evaluations", "logs"}) {
    const auto dir = out.path() / sub;
    std::filesystem::create_directories(dir);
    std::filesystem::create_directory_symlink(elsewhere, dir / sub);
    const auto r = run_cmcl(eval + dir.string());
    EXPECT_EQ(r.exit_code, 2) << sub << ": " << r.err;
    EXPECT_NE(r.err.find("symbolic link"), std::string::npos) << r.err;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(elsewhere), std::filesystem::directory_iterator{}), 1);
}

/// Runs `cmcl ARGS -o DIR`, ends it by SIGTERM once a hidden file whose name holds `marker` appears
/// in DIR, and expects it to die of the signal without leaving a hidden temporary behind.
void expect_no_temporaries_after_sigterm(const std::string& args, const std::string& marker) {
  testing::TempDir out;
  const std::string dir = out.file("run");
  const std::string script = std::string(CMCL_BINARY) + " " + args + " -o " + dir +
                             " >/dev/null 2>&1 & p=$!; for i in $(seq 400); do ls -a " + dir + " 2>/dev/null | grep -q " + marker +
                             " && break; sleep 0.05; done; kill -TERM $p; wait $p; echo $? > " + out.file("status");
  ASSERT_EQ(std::system(("sh -c '" + script + "'").c_str()), 0);
  EXPECT_EQ(testing::file_bytes(out.file("status")), "143\n");  // ended by the signal, as before
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

// A run ended by SIGTERM while it writes its event log, or its video, leaves no hidden temporary behind.
TEST(OutputFolderSafety, ASignalLeavesNoTemporaries) {
  const std::string demo = std::string(CMCL_SOURCE_DIR) + "/scenarios/demo.yaml";
  expect_no_temporaries_after_sigterm("run " + demo + " --method naive", "partial-");
  expect_no_temporaries_after_sigterm("run " + demo + " --method mcl --video", "partial.mp4");
}

}  // namespace
}  // namespace cmcl::apps
