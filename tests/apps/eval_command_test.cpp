// cmcl eval: the --quick smoke test of the paper's experiment (every cell of the table filled),
// and --shard plus merge giving the same results as a single run.

#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

/// results.csv without the wall-time column (the only one that may differ between runs).
std::string results_without_wall_time(const std::filesystem::path& file) {
  std::istringstream in(testing::file_bytes(file));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i != 16) out += fields[i] + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(EvalCommand, QuickSuiteFillsEveryCellOfTheTable) {
  testing::TempDir out;
  const auto r = run_cmcl("eval --suite paper --quick --jobs 2 -o " + out.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = testing::file_bytes(out.path() / "table.md");
  for (const char* method : {"| mcl |", "| thinning |", "| naive |", "| fox |", "| prorok |", "| kmeans |", "| compresspp |"}) {
    const auto row = table.find(method);
    ASSERT_NE(row, std::string::npos) << method;
    const std::string line = table.substr(row, table.find('\n', row) - row);
    EXPECT_EQ(line.find("| - |"), std::string::npos) << line;  // a cell without runs
    for (const char* env : {"env1", "env2", "env3"}) EXPECT_NE(table.find(env), std::string::npos);
  }
  for (const char* f : {"results.csv", "bandwidth.md", "success_rate.png", "convergence.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out.path() / f)) << f;
  }
}

TEST(EvalCommand, ShardsMergedEqualASingleRunAndRunsResume) {
  testing::TempDir suite, whole, one, two, merged;
  std::filesystem::copy_file(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml", suite.path() / "env3_01.yaml");
  const std::string common = "eval --suite " + suite.path().string() + " --methods mcl,thinning --repeats 2 --jobs 1 ";
  ASSERT_EQ(run_cmcl(common + "-o " + whole.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl(common + "--shard 1/2 -o " + one.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl(common + "--shard 2/2 -o " + two.path().string()).exit_code, 0);
  const auto m = run_cmcl("eval merge " + one.path().string() + " " + two.path().string() + " -o " + merged.path().string());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const std::string expected = results_without_wall_time(whole.path() / "results.csv");
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 5);  // header and 2 methods x 2 repeats
  EXPECT_EQ(results_without_wall_time(merged.path() / "results.csv"), expected);
  EXPECT_NE(results_without_wall_time(one.path() / "results.csv"), expected);
  // Run again: everything is done already and the results stay.
  const auto again = run_cmcl(common + "-o " + whole.path().string());
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("4 already done"), std::string::npos) << again.err;
  EXPECT_EQ(results_without_wall_time(whole.path() / "results.csv"), expected);
}

TEST(EvalCommand, BrokenFilesAreRedoneOrRefusedAndNothingIsDoubled) {
  testing::TempDir suite, whole, one, two, scratch;
  std::filesystem::copy_file(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml", suite.path() / "env3_01.yaml");
  const std::string common = "eval --suite " + suite.path().string() + " --methods mcl,thinning --repeats 1 --jobs 1 ";
  ASSERT_EQ(run_cmcl(common + "-o " + whole.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl(common + "--shard 1/2 -o " + one.path().string()).exit_code, 0);
  const std::string expected = results_without_wall_time(whole.path() / "results.csv");

  // Merging an output with itself, or outputs that share an evaluation, is refused.
  const auto twice = run_cmcl("eval merge " + one.path().string() + " " + one.path().string() + " -o " + scratch.path().string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("given twice"), std::string::npos) << twice.err;
  const auto overlap = run_cmcl("eval merge " + whole.path().string() + " " + one.path().string() + " -o " + scratch.path().string());
  EXPECT_EQ(overlap.exit_code, 2);
  EXPECT_NE(overlap.err.find("is also in"), std::string::npos) << overlap.err;

  // A cut file and a file of another task are done again on resume; the results do not change.
  const auto evaluations = whole.path() / "evaluations";
  const auto mcl = evaluations / "env3_01__mcl__r0.csv";
  const auto thinning = evaluations / "env3_01__thinning__r0.csv";
  const std::string thinning_rows = testing::file_bytes(thinning);
  std::ofstream(mcl, std::ios::trunc) << thinning_rows.substr(0, thinning_rows.find('\n') + 1);  // the header only
  std::ofstream(thinning, std::ios::trunc) << testing::file_bytes(one.path() / "evaluations" / "env3_01__mcl__r0.csv");
  const auto resumed = run_cmcl(common + "-o " + whole.path().string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("env3_01__mcl__r0.csv: no results rows"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("a row of evaluation env3_01__mcl__r0, expected env3_01__thinning__r0"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("0 already done"), std::string::npos) << resumed.err;
  EXPECT_EQ(results_without_wall_time(whole.path() / "results.csv"), expected);

  // A flipped byte in the recorded log is found before anything is replayed.
  const auto log = whole.path() / "logs" / "env3_01.log";
  std::string bytes = testing::file_bytes(log);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  std::ofstream(log, std::ios::binary | std::ios::trunc) << bytes;
  std::filesystem::remove(mcl);
  const auto corrupt = run_cmcl(common + "-o " + whole.path().string());
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_NE(corrupt.err.find("checksum mismatch"), std::string::npos) << corrupt.err;
  EXPECT_FALSE(std::filesystem::exists(mcl));
}

TEST(EvalCommand, KilledThenResumedGivesTheSameResults) {
  testing::TempDir suite, whole, killed;
  std::filesystem::copy_file(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml", suite.path() / "env3_01.yaml");
  const std::string common = "eval --suite " + suite.path().string() + " --methods mcl,thinning,naive --repeats 2 --jobs 2 ";
  ASSERT_EQ(run_cmcl(common + "-o " + whole.path().string()).exit_code, 0);
  // kill -9 at three moments: while the log is recorded, during the evaluations, near the end.
  for (const char* after : {"0.3", "1.5", "3"}) {
    const std::string command =
        "timeout -s KILL " + std::string(after) + " " + CMCL_BINARY + " " + common + "-o " + killed.path().string() + " >/dev/null 2>&1";
    [[maybe_unused]] const int status = std::system(command.c_str());
  }
  const auto resumed = run_cmcl(common + "-o " + killed.path().string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(results_without_wall_time(killed.path() / "results.csv"), results_without_wall_time(whole.path() / "results.csv"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(killed.path())) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << "left over: " << e.path();
  }
}

TEST(EvalCommand, BadOptionsExitTwo) {
  testing::TempDir out;
  const std::string o = " -o " + out.path().string();
  EXPECT_EQ(run_cmcl("eval --suite paper --shard 3/2" + o).exit_code, 2);
  EXPECT_EQ(run_cmcl("eval --suite paper --methods mcl,nope" + o).exit_code, 2);
  EXPECT_EQ(run_cmcl("eval --suite /no/such/folder" + o).exit_code, 2);
  EXPECT_EQ(run_cmcl("eval merge" + o).exit_code, 2);
  testing::TempDir empty;
  EXPECT_EQ(run_cmcl("eval merge " + empty.path().string() + o).exit_code, 2);  // not an eval output
}

}  // namespace
}  // namespace cmcl::apps
