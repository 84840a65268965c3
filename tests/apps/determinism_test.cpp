// Same scenario and seed give byte-identical outputs in two processes, whatever the thread count
// (the determinism contract, docs/determinism.md). Timing fields (sim.json wall time,
// exchanges.csv *_ms) are the only outputs allowed to differ.

#include "run_binary.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

const std::string kScenario = std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_00.yaml";

TEST(Determinism, SimOutputsAreByteIdenticalAcrossProcesses) {
  testing::TempDir a, b, c;
  ASSERT_EQ(run_cmcl("sim " + kScenario + " -o " + a.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl("sim " + kScenario + " -o " + b.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl("sim " + kScenario + " --seed 99 -o " + c.path().string()).exit_code, 0);
  for (const char* f : {"A_gt.tum", "B_gt.tum", "detections.csv", "events.log"}) {
    const std::string x = testing::file_bytes(a.file(f));
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, testing::file_bytes(b.file(f))) << f;
  }
  // Another seed changes the noise (detections, the log) but not the ground truth.
  EXPECT_EQ(testing::file_bytes(a.file("A_gt.tum")), testing::file_bytes(c.file("A_gt.tum")));
  EXPECT_NE(testing::file_bytes(a.file("events.log")), testing::file_bytes(c.file("events.log")));
}

TEST(Determinism, RunOutputsDoNotDependOnThreadsOrReplay) {
  testing::TempDir one, two, replay;
  const std::string run = "run " + kScenario + " --method compresspp --particles 1000 ";
  ASSERT_EQ(run_cmcl(run + "--threads 1 -o " + one.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl(run + "--threads 2 -o " + two.path().string()).exit_code, 0);
  ASSERT_EQ(run_cmcl(run + "--from-log " + one.file("events.log") + " -o " + replay.path().string()).exit_code, 0);
  for (const char* f : {"A_gt.tum", "A_est.tum", "B_gt.tum", "B_est.tum"}) {
    const std::string x = testing::file_bytes(one.file(f));
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, testing::file_bytes(two.file(f))) << f;
    EXPECT_EQ(x, testing::file_bytes(replay.file(f))) << f;
  }
  // metrics.json, parsed, is the same but for its wall times; its seed is the log's.
  const auto metrics = [](const testing::TempDir& dir) {
    auto j = nlohmann::json::parse(testing::file_bytes(dir.file("metrics.json")));
    EXPECT_GT(j["timing_ms"]["B"]["update_ms_total"].get<double>(), 0.0);
    EXPECT_GT(j["timing_ms"]["B"]["fuse_ms_total"].get<double>(), 0.0);
    j.erase("wall_time_s");
    j.erase("timing_ms");
    return j;
  };
  const auto m = metrics(one);
  EXPECT_EQ(m["method"], "compresspp");
  EXPECT_EQ(m["particles"], 1000);
  EXPECT_TRUE(m["robots"]["B"]["received_message"].get<bool>());
  EXPECT_EQ(m, metrics(two));
  EXPECT_EQ(m, metrics(replay));
}

}  // namespace
}  // namespace cmcl::apps
