// cmcl eval: the --quick smoke test of the paper's experiment (every cell of the table filled),
// and --shard plus merge giving the same results as a single run.

#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

/// Whether a results or exchanges column is a wall time (wall_s and the in-loop timings), the only
/// columns that may differ between runs.
bool is_timing_column(const std::string& name) {
  return name == "wall_s" || name.ends_with("_ms_median") || name.ends_with("_ms_total") || name == "compress_ms" || name == "fuse_ms";
}

/// results.csv without its wall-time columns.
std::string results_without_wall_time(const std::filesystem::path& file) {
  std::istringstream in(testing::file_bytes(file));
  std::string out;
  std::vector<bool> timing;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (timing.empty()) {
      for (const auto& name : fields) timing.push_back(is_timing_column(name));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i >= timing.size() || !timing[i]) out += fields[i] + ",";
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
  EXPECT_EQ(results_without_wall_time(merged.path() / "exchanges.csv"), results_without_wall_time(whole.path() / "exchanges.csv"));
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
  // The one log, named by the scenario and its fingerprint.
  std::filesystem::path log;
  for (const auto& e : std::filesystem::directory_iterator(whole.path() / "logs")) log = e.path();
  ASSERT_TRUE(log.filename().string().starts_with("env3_01-")) << log;
  std::string bytes = testing::file_bytes(log);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  std::ofstream(log, std::ios::binary | std::ios::trunc) << bytes;
  std::filesystem::remove(mcl);
  const auto corrupt = run_cmcl(common + "-o " + whole.path().string());
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_NE(corrupt.err.find("checksum mismatch"), std::string::npos) << corrupt.err;
  EXPECT_FALSE(std::filesystem::exists(mcl));
}

TEST(EvalCommand, EveryMessageOfEveryEvaluationIsInExchangesCsv) {
  testing::TempDir suite, out;
  std::filesystem::copy_file(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml", suite.path() / "env3_01.yaml");
  const std::string command = "eval --suite " + suite.path().string() +
                              " --methods mcl,thinning,naive --repeats 2 --set exchange.fusion=gated --set particles=500 -o " +
                              out.path().string();
  const auto r = run_cmcl(command);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = [](const std::filesystem::path& file) {
    std::istringstream in(testing::file_bytes(file));
    std::vector<std::vector<std::string>> table;
    for (std::string line; std::getline(in, line);) {
      table.emplace_back();
      std::stringstream s(line);
      for (std::string f; std::getline(s, f, ',');) table.back().push_back(f);
    }
    return table;
  };
  const auto column = [](const std::vector<std::string>& header, const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const auto results = rows(out.path() / "results.csv");
  const auto messages = rows(out.path() / "exchanges.csv");
  ASSERT_GT(messages.size(), 1u);
  const auto& h = messages[0];
  ASSERT_EQ(std::vector<std::string>(h.begin(), h.begin() + 4),
            (std::vector<std::string>{"scenario", "repeat", "exchange.fusion", "particles"}));
  std::size_t received = 0;
  for (std::size_t i = 1; i < results.size(); ++i) received += std::stoul(results[i][column(results[0], "exchanges")]);
  EXPECT_EQ(messages.size() - 1, received);  // every message of env3_01 reaches B
  for (std::size_t i = 1; i < messages.size(); ++i) {
    EXPECT_EQ(messages[i][0], "env3_01");
    EXPECT_EQ(messages[i][2], "gated");
    if (messages[i][column(h, "method")] == "naive") {
      EXPECT_EQ(messages[i][column(h, "message_truth_mass")], messages[i][column(h, "sender_truth_mass")]);
    }
  }
  // An evaluation whose messages file is missing is done again, and the table is as before.
  const std::string before = results_without_wall_time(out.path() / "exchanges.csv");
  std::filesystem::remove(out.path() / "exchanges" / "exchange.fusion=gated+particles=500__env3_01__thinning__r1.csv");
  const auto again = run_cmcl(command);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("are missing"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("5 already done"), std::string::npos) << again.err;
  EXPECT_EQ(results_without_wall_time(out.path() / "exchanges.csv"), before);
}

TEST(EvalCommand, ResultsOfTwoScenariosOfOneNameNeverMix) {
  testing::TempDir suite, edited, first, second, scratch;
  const std::string source = std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml";
  std::filesystem::copy_file(source, suite.path() / "env3_01.yaml");
  std::filesystem::copy_file(source, edited.path() / "env3_01.yaml");
  std::ofstream(edited.path() / "env3_01.yaml", std::ios::app) << "particles: 700\n";  // another scenario of the same name
  const std::string common = " --repeats 1 --jobs 1 -o ";
  ASSERT_EQ(run_cmcl("eval --suite " + suite.path().string() + " --methods mcl" + common + first.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl("eval --suite " + edited.path().string() + " --methods thinning" + common + second.path().string()).exit_code, 0);

  // Against a folder that is no output: refused before anything of the report is rewritten.
  std::filesystem::remove(first.path() / "table.md");
  const auto against = run_cmcl("report " + first.path().string() + " --against " + scratch.path().string());
  EXPECT_EQ(against.exit_code, 2);
  EXPECT_NE(against.err.find("cannot read the results"), std::string::npos) << against.err;
  EXPECT_FALSE(std::filesystem::exists(first.path() / "table.md"));
  EXPECT_FALSE(std::filesystem::exists(first.path() / "against.md"));
  ASSERT_EQ(run_cmcl("report " + first.path().string()).exit_code, 0);

  // Disjoint keys, different scenarios: refused, and nothing written.
  const auto merged = run_cmcl("eval merge " + first.path().string() + " " + second.path().string() + " -o " + scratch.path().string());
  EXPECT_EQ(merged.exit_code, 2);
  EXPECT_NE(merged.err.find("results of another scenario named env3_01"), std::string::npos) << merged.err;
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "results.csv"));
  // Nor are the two tables pasted into one drawn as one report.
  const std::string other = testing::file_bytes(second.path() / "results.csv");
  std::ofstream(scratch.path() / "results.csv") << testing::file_bytes(first.path() / "results.csv") << other.substr(other.find('\n') + 1);
  const auto report = run_cmcl("report " + scratch.path().string());
  EXPECT_EQ(report.exit_code, 2);
  EXPECT_NE(report.err.find("results of another scenario named env3_01"), std::string::npos) << report.err;

  // The scenario edited after its evaluation: its result is done again, not kept.
  const auto resumed = run_cmcl("eval --suite " + edited.path().string() + " --methods mcl" + common + first.path().string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("the scenario has changed since"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("0 already done"), std::string::npos) << resumed.err;
}

TEST(EvalCommand, APointOfManySettingsFitsAFileName) {
  // Nine settings make a label beyond the 255 bytes of a file name: the result file takes a
  // shortened name, and a resume and a merge find it again.
  testing::TempDir suite, out, merged;
  std::filesystem::copy_file(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml", suite.path() / "env3_01.yaml");
  std::string settings;
  for (const char* key : {"point_fusion", "kmeans_reciprocal", "filter_starts", "detections", "exchange_gate", "kmeans_clustering",
                          "prorok", "sensor_model", "det"}) {
    settings += std::string(" --set original.") + key + "=false";
  }
  const std::string command =
      "eval --suite " + suite.path().string() + " --methods mcl --repeats 1" + settings + " -o " + out.path().string();
  const auto first = run_cmcl(command);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  for (const auto& e : std::filesystem::directory_iterator(out.path() / "evaluations")) {
    EXPECT_LE(e.path().filename().string().size(), 210u) << e.path();
  }
  const auto again = run_cmcl(command);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("1 already done"), std::string::npos) << again.err;
  const auto m = run_cmcl("eval merge " + out.path().string() + " -o " + merged.path().string());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(results_without_wall_time(merged.path() / "results.csv"), results_without_wall_time(out.path() / "results.csv"));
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

/// The rows of results.csv whose columns `key` hold `value`, without their wall-time columns.
std::string rows_where(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& where) {
  std::istringstream in(results_without_wall_time(file));
  std::string header, out;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string f; std::getline(h, f, ',');) names.push_back(f);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    bool keep = true;
    for (const auto& [key, value] : where) {
      const auto at = std::find(names.begin(), names.end(), key) - names.begin();
      keep = keep && static_cast<std::size_t>(at) < fields.size() && fields[static_cast<std::size_t>(at)] == value;
    }
    if (keep) out += line + "\n";
  }
  return out;
}

TEST(EvalCommand, SweepPointsAreTheRunsOfTheirSettingsAndCarryTheirValues) {
  testing::TempDir suite, sweep, single, one, two, merged, bad;
  std::filesystem::copy_file(std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml", suite.path() / "env3_01.yaml");
  const std::string common =
      "eval --suite " + suite.path().string() + " --methods mcl,thinning,compresspp --repeats 1 --jobs 2 --set particles=600 ";
  const std::string sweep_args = common + "--sweep budget=8,32 --sweep channel.drop_probability=0,0.5 ";
  const auto swept = run_cmcl(sweep_args + "-o " + sweep.path().string());
  ASSERT_EQ(swept.exit_code, 0) << swept.err;
  const auto results = sweep.path() / "results.csv";
  EXPECT_TRUE(testing::file_bytes(results).starts_with("scenario,"));
  EXPECT_NE(testing::file_bytes(results).find(",particles,budget,channel.drop_probability\n"), std::string::npos);
  for (const char* f : {"sweep.md", "pareto.png", "cost.png", "cost.md"}) EXPECT_TRUE(std::filesystem::exists(sweep.path() / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(sweep.path() / "table.md"));  // pooled over points it would mislead
  // Points that change neither the world nor the sensors share one event log.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(sweep.path() / "logs"), std::filesystem::directory_iterator()), 1);
  // Every point's rows are those of a run with its values set.
  for (const char* budget : {"8", "32"}) {
    for (const char* drop : {"0", "0.5"}) {
      testing::TempDir alone;
      const auto r =
          run_cmcl(common + "--set budget=" + budget + " --set channel.drop_probability=" + drop + " -o " + alone.path().string());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const std::string rows = rows_where(results, {{"budget", budget}, {"channel.drop_probability", drop}});
      EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 3) << budget << " " << drop;
      EXPECT_EQ(rows_where(alone.path() / "results.csv", {}), rows) << budget << " " << drop;
    }
  }
  // The size sent is the budget's: thinning and Compress++ send 8 points at budget 8.
  EXPECT_NE(rows_where(results, {{"method", "compresspp"}, {"budget", "8"}, {"elements_per_message", "8"}}), "");
  EXPECT_NE(rows_where(results, {{"method", "thinning"}, {"budget", "32"}, {"elements_per_message", "32"}}), "");
  // A sweep shards and merges like any evaluation.
  ASSERT_EQ(run_cmcl(sweep_args + "--shard 1/2 -o " + one.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl(sweep_args + "--shard 2/2 -o " + two.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl("eval merge " + one.path().string() + " " + two.path().string() + " -o " + merged.path().string()).exit_code, 0);
  EXPECT_EQ(results_without_wall_time(merged.path() / "results.csv"), results_without_wall_time(results));

  // Bad keys and values exit 2 naming them, before anything is written.
  const std::string out = " -o " + (bad.path() / "out").string();
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--sweep robots[*].lidar.beamz=90,180", "robots[0].lidar.beamz: unknown key"},
           {"--set robots[*].lidar.beams=many", "robots[0].lidar.beams: expected an integer, got 'many'"},
           {"--set robots[2].lidar.beams=90", "expected an index below 2 or *, got '2'"},
           {"--set budget=0", "budget: expected an integer in [1, "},
           {"--sweep reciprocal_alpha=0,2", "reciprocal_alpha: expected a number in [0, 1], got '2'"},
           {"--set budget=8 --sweep budget=16,32", "budget: given twice"},
           {"--sweep seed=1,2", "seed: is also a results column"},
           {"--set channel", "expected KEY=VALUE"}}) {
    const auto r = run_cmcl(common + args + out);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(bad.path() / "out" / "evaluations")) << args;  // nothing ran
  }
}

}  // namespace
}  // namespace cmcl::apps
