// Scenario files that look valid and once broke a run (tests/data/scenarios/hostile/README.md):
// `cmcl scenario check` and the runs agree on each, both running it or both refusing it with the
// same message and exit code 2, never a signal.

#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

TEST(HostileInputs, CheckAndRunsAgreeWithoutASignal) {
  const auto dir = std::filesystem::path(CMCL_TEST_DATA_DIR) / "scenarios" / "hostile";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    const bool runs = first.rfind("# runs", 0) == 0;
    const std::string expected = runs ? "" : first.substr(std::string("# expect: ").size());
    ASSERT_TRUE(runs || first.rfind("# expect: ", 0) == 0) << first;
    testing::TempDir out;
    for (const std::string& command :
         {"scenario check " + file, "sim " + file + " -o " + out.file("sim"), "run " + file + " --method thinning -o " + out.file("run")}) {
      const auto r = run_cmcl(command);
      EXPECT_EQ(r.exit_code, runs ? 0 : 2) << command << "\n" << r.err;
      if (!runs) {
        EXPECT_NE(r.err.find(expected), std::string::npos) << command << "\n" << r.err;
      }
    }
    ++cases;
  }
  EXPECT_GE(cases, 12);
}

}  // namespace
}  // namespace cmcl::apps
