// cmcl run --bag, cmcl run --from-bag and cmcl export bag from the command line: the round trip,
// the corpus of invalid bags and topic maps (tests/data/bags), and usage errors.

#include "invalid_corpus.hpp"
#include "run_binary.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

const std::string kBags = std::string(CMCL_TEST_DATA_DIR) + "/bags";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// metrics.json without its wall times and revision.
nlohmann::json results_of(const std::string& dir) {
  auto j = nlohmann::json::parse(slurp(dir + "/metrics.json"));
  j.erase("wall_time_s"), j.erase("timing_ms"), j.erase("revision");
  for (auto& [name, robot] : j["robots"].items()) {
    for (const char* key :
         {"compress_ms_median", "compress_ms_total", "fuse_ms_median", "fuse_ms_total", "update_ms_median", "update_ms_total"}) {
      robot.erase(key);
    }
  }
  return j;
}

TEST(BagCommand, FromTheBagAsFromTheLog) {
  testing::TempDir dir;
  const std::string tiny = kBags + "/tiny.yaml";
  ASSERT_EQ(run_cmcl("run " + tiny + " --method kmeans -o " + dir.file("run") + " --bag").exit_code, 0);
  const auto bag = run_cmcl("run --from-bag " + dir.file("run") + " --method kmeans -o " + dir.file("bag"));
  ASSERT_EQ(bag.exit_code, 0) << bag.err;
  ASSERT_EQ(run_cmcl("run " + tiny + " --from-log " + dir.file("run/events.log") + " --method kmeans -o " + dir.file("log")).exit_code, 0);
  EXPECT_EQ(results_of(dir.file("bag")), results_of(dir.file("log")));
  for (const char* file : {"A_est.tum", "B_2_est.tum", "A_gt.tum"})
    EXPECT_EQ(slurp(dir.file("bag/") + file), slurp(dir.file("log/") + file)) << file;
  // A run folder whose metrics.json does not say what export needs is refused, naming the key.
  std::filesystem::copy(dir.file("run"), dir.file("broken"), std::filesystem::copy_options::recursive);
  for (const auto& [json, part] : std::vector<std::pair<std::string, std::string>>{
           {"{\"seed\": \"x\"}", "seed: \"x\", expected a seed"},
           {"{\"seed\": -1, \"method\": \"mcl\", \"particles\": 5}", "seed: -1, expected a seed"},
           {"{\"seed\": 1, \"method\": \"nope\", \"particles\": 5}", "method: unknown method 'nope'"},
           {"{\"seed\": 1, \"method\": \"mcl\", \"particles\": 2.5}", "particles: 2.5, expected a particle count"},
           {"[1, 2]", "seed: missing"}}) {
    std::ofstream(dir.file("broken/metrics.json")) << json;
    const auto r = run_cmcl("export bag " + dir.file("broken"));
    EXPECT_EQ(r.exit_code, 2) << json;
    EXPECT_NE(r.err.find("metrics.json: " + part), std::string::npos) << r.err;
  }
  // A simulation only is exported too, and a folder without its scenario is refused.
  ASSERT_EQ(run_cmcl("sim " + tiny + " -o " + dir.file("sim")).exit_code, 0);
  const auto exported = run_cmcl("export bag " + dir.file("sim"));
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_GT(std::filesystem::file_size(dir.file("sim/run.mcap")), 1000u);
  std::filesystem::remove(dir.file("sim/scenario.yaml"));
  const auto missing = run_cmcl("export bag " + dir.file("sim"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("scenario.yaml"), std::string::npos) << missing.err;
}

TEST(BagCommand, InvalidBagsExit2NamingTheFileAndTheRecord) {
  std::ifstream list(kBags + "/invalid/expected.txt");
  int cases = 0;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const std::string bag = kBags + "/invalid/" + line.substr(0, tab), part = line.substr(tab + 1);
    testing::TempDir dir;
    const auto r = run_cmcl("run --from-bag " + bag + " --method thinning -o " + dir.file("out"));
    EXPECT_EQ(r.exit_code, 2) << bag << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: " + bag, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    ++cases;
  }
  EXPECT_GE(cases, 8);
}

TEST(BagCommand, InvalidTopicMapsExit2) {
  testing::TempDir dir;
  ASSERT_EQ(run_cmcl("run " + kBags + "/tiny.yaml --method thinning -o " + dir.file("run") + " --bag").exit_code, 0);
  const std::string map = std::string(CMCL_SOURCE_DIR) + "/world/maps/env1.yaml";
  int cases = 0;
  for (const auto& c : testing::invalid_corpus(kBags + "/topics-invalid")) {
    const auto r = run_cmcl("run --from-bag " + dir.file("run/run.mcap") + " --topics " + c.file.string() + " --map " + map +
                            " --method thinning -o " + dir.file("out"));
    EXPECT_EQ(r.exit_code, 2) << c.file << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

TEST(BagCommand, UsageErrors) {
  testing::TempDir dir;
  const std::string tiny = kBags + "/tiny.yaml";
  for (const std::string& args :
       {"run " + tiny + " --from-bag x.mcap --method mcl -o " + dir.file("o"), "run --method mcl -o " + dir.file("o"),
        "run --from-bag x.mcap --topics t.yaml --method mcl -o " + dir.file("o"),
        "run " + tiny + " --map m.yaml --method mcl -o " + dir.file("o")}) {
    const auto r = run_cmcl(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("usage:"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace cmcl::apps
