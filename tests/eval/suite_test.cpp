#include "cmcl/eval/suite.hpp"
#include "cmcl/eval/results_table.hpp"

#include "cmcl/core/input_error.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <string>

namespace cmcl::eval {
namespace {

TEST(SuiteLock, ASecondWriterIsRefusedAndToldWhoHoldsTheFolder) {
  testing::TempDir dir;
  {
    const SuiteLock first(dir.path());
    try {
      const SuiteLock second(dir.path());
      FAIL() << "a second lock on the same folder";
    } catch (const cmcl::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("another cmcl eval (process " + std::to_string(::getpid()) + ") is writing this folder"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(SuiteLock again(dir.path()));  // released with the first
}

TEST(EvaluationFile, OnlyCompleteFilesOfTheirOwnTaskAreRead) {
  testing::TempDir dir;
  const std::string header = results_csv_header() + "\n";
  const auto problem = [&](const std::string& text, const std::string& key) {
    const std::string file = dir.write("e.csv", text);
    try {
      read_evaluation_file(file, key);
      return std::string();
    } catch (const cmcl::InputError& e) {
      return std::string(e.what());
    }
  };
  EvaluationResult r;
  r.task = {"s.yaml", "s", "env1", localization::MethodId(), 0, {}, 0};
  r.summary.robot = "B";
  const std::string row = results_csv_row(r) + "\n";
  EXPECT_EQ(problem(header + row, "s__mcl__r0"), "");
  EXPECT_NE(problem("", "s__mcl__r0").find("expected the results header"), std::string::npos);
  EXPECT_NE(problem(header, "s__mcl__r0").find("no results rows"), std::string::npos);
  EXPECT_NE(problem(header + row, "s__mcl__r1").find("a row of evaluation s__mcl__r0, expected s__mcl__r1"), std::string::npos);
  EXPECT_NE(problem(header + row + row, "s__mcl__r0").find(":3: robot: robot B twice"), std::string::npos);
  EXPECT_NE(problem(header + row.substr(0, row.size() / 2) + "\n", "s__mcl__r0").find(":2: expected"), std::string::npos);
  std::string bad_seed = row;
  bad_seed.replace(bad_seed.find(",B,") + 3, 0, "x");
  EXPECT_NE(problem(header + bad_seed, "s__mcl__r0"), "");
}

TEST(Sweep, PointsAreEveryCombinationAfterTheFixedSettings) {
  const auto points = sweep_points({{"particles", "500"}}, {parse_sweep("budget=8,64"), parse_sweep("channel.latency_s=0,0.1,0.2")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(point_label(points[0]), "particles=500+budget=8+channel.latency_s=0");
  EXPECT_EQ(point_label(points[1]), "particles=500+budget=8+channel.latency_s=0.1");
  EXPECT_EQ(point_label(points[5]), "particles=500+budget=64+channel.latency_s=0.2");
  EXPECT_EQ(sweep_points({}, {}), std::vector<SweepPoint>{SweepPoint{}});
  EXPECT_EQ(point_label({}), "");
  EXPECT_EQ(parse_setting("robots[*].lidar.beams=90", "--set"), (Setting{"robots[*].lidar.beams", "90"}));
  EXPECT_THROW(parse_setting("=90", "--set"), cmcl::InputError);
  EXPECT_THROW(parse_sweep("budget=8,"), cmcl::InputError);
  // The exchange keys reach the methods' configuration; the others are the scenario's.
  const SweepPoint point{{"budget", "16"}, {"reciprocal_alpha", "0"}, {"particles", "500"}};
  const auto config = exchange_config(point);
  EXPECT_EQ(config.reciprocal_alpha, 0.0);
  EXPECT_EQ(config.of<localization::Thinning>().k, 16);
  EXPECT_EQ(config.of<localization::CompressPP>().max_points, 16);
  EXPECT_EQ(config.of<localization::Fox>().max_leaves, 16);
  EXPECT_EQ(scenario_settings(point), (std::vector<Setting>{{"particles", "500"}}));
}

TEST(Sweep, TasksOfAPointReplayTheLogOfWhatItSimulates) {
  const std::string file = std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/env3_01.yaml";
  const std::vector<SweepPoint> points = {{{"budget", "8"}}, {{"budget", "64"}}, {{"robots[*].lidar.beams", "90"}}};
  const auto tasks = make_tasks({file}, {localization::MethodId()}, 2, false, 0, 1, points);
  ASSERT_EQ(tasks.size(), 6u);
  EXPECT_EQ(tasks[0].key(), "budget=8__env3_01__mcl__r0");
  EXPECT_EQ(tasks[0].fingerprint, tasks[2].fingerprint);  // the budget changes the exchange only
  EXPECT_NE(tasks[0].fingerprint, tasks[4].fingerprint);  // the beams change the sensor data
  EXPECT_EQ(evaluation_units(tasks).size(), 6u);          // (point, scenario, repeat)
  // A shard keeps whole units across the points.
  EXPECT_EQ(make_tasks({file}, {localization::MethodId()}, 2, false, 1, 4, points).size(), 2u);
}

}  // namespace
}  // namespace cmcl::eval
