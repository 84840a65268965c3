#include "cmcl/eval/suite.hpp"

#include "cmcl/input_error.hpp"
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
  r.task = {"s.yaml", "s", "env1", localization::MethodId(), 0};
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

}  // namespace
}  // namespace cmcl::eval
