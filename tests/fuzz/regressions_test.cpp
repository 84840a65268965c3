// The fuzz targets' findings (fuzz/README.md): every file in tests/data/fuzz-regressions/<target>/
// once crashed, hung or tripped a sanitizer in that target; each goes through the target's own
// entry point and must end in a result or a documented error. The seeds in fuzz/corpus/<target>/
// must be read as valid, so a format change that outdates them shows here.

#include "targets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace cmcl::fuzz {
namespace {

struct Target {
  const char* name;
  bool (*input)(Bytes);
};
// Test names show the target's name.
void PrintTo(const Target& target, std::ostream* out) { *out << target.name; }

const Target kTargets[] = {
    {"scenario", scenario_input}, {"world", world_input},     {"ros_map", ros_map_input}, {"event_log", event_log_input},
    {"message", message_input},   {"results", results_input}, {"bag", bag_input}};

/// The regular files in `dir` (none when it does not exist), sorted.
std::vector<std::filesystem::path> files_under(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Feeds every file under `dir` to the target; with `valid`, each must also be read as valid.
void expect_every_input_handled(const Target& target, const std::filesystem::path& dir, bool valid) {
  for (const auto& file : files_under(dir)) {
    SCOPED_TRACE(file.string());
    const auto bytes = read_bytes(file);
    bool accepted = false;
    EXPECT_NO_THROW(accepted = target.input(bytes));
    if (valid) {
      EXPECT_TRUE(accepted) << "a seed must be a valid input; regenerate it (fuzz/README.md)";
    }
  }
}

class FuzzTarget : public ::testing::TestWithParam<Target> {};

std::filesystem::path regressions(const Target& target) {
  return std::filesystem::path(CMCL_TEST_DATA_DIR) / "fuzz-regressions" / target.name;
}

TEST_P(FuzzTarget, EveryRegressionInputEndsInAResultOrADocumentedError) {
  expect_every_input_handled(GetParam(), regressions(GetParam()), false);
}

// Findings not fixed yet, in <target>/open/ (fuzz/README.md): run them with
// --gtest_also_run_disabled_tests; once one passes, move it up into <target>/.
TEST_P(FuzzTarget, DISABLED_OpenFindingsEndInAResultOrADocumentedError) {
  expect_every_input_handled(GetParam(), regressions(GetParam()) / "open", false);
}

TEST_P(FuzzTarget, EverySeedIsReadAsValid) {
  const auto dir = std::filesystem::path(CMCL_SOURCE_DIR) / "fuzz" / "corpus" / GetParam().name;
  EXPECT_FALSE(files_under(dir).empty()) << dir.string() << ": no seeds";
  expect_every_input_handled(GetParam(), dir, true);
}

INSTANTIATE_TEST_SUITE_P(Fuzz, FuzzTarget, ::testing::ValuesIn(kTargets),
                         [](const ::testing::TestParamInfo<Target>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace cmcl::fuzz
