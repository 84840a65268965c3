// cmcl compress: every method of the registry on a point file, its JSON line parsed.

#include "run_binary.hpp"

#include "cmcl/localization/exchange/registry.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

/// 2000 points in two blobs, as x,y with a header.
std::string write_points(const testing::TempDir& dir) {
  const std::string path = dir.file("points.csv");
  std::ofstream out(path);
  out << "x,y\n";
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) out << (i % 2 ? -2.0 : 2.0) + 0.3 * rng.normal() << "," << 0.3 * rng.normal() << "\n";
  return path;
}

TEST(CompressCommand, EveryMethodWritesItsRepresentativesAndOneJsonLine) {
  testing::TempDir dir;
  const std::string points = write_points(dir);
  for (const auto method : localization::MethodId::all()) {
    if (method.is_mcl()) continue;
    const std::string name(method.name()), out = dir.file(name + ".csv");
    const auto r = run_cmcl("compress " + points + " --method " + name + " -o " + out + " --seed 4");
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], name);
    EXPECT_EQ(j["n_in"], 2000);
    const std::size_t n_out = j["n_out"];
    EXPECT_EQ(j["bytes"].get<std::size_t>(), 32 + n_out * method.info()->element_floats * 4) << name;
    EXPECT_GE(j["mmd"].get<double>(), 0.0);
    // OUT.csv: a header and n_out rows x,y,w whose weights sum to 1.
    std::ifstream in(out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "x,y,w");
    double total = 0.0;
    std::size_t rows = 0;
    while (std::getline(in, line)) {
      total += std::stod(line.substr(line.rfind(',') + 1));
      ++rows;
    }
    EXPECT_EQ(rows, n_out) << name;
    EXPECT_NEAR(total, 1.0, 1e-6) << name;
  }
}

TEST(CompressCommand, SizeOptionFollowsTheRegistry) {
  testing::TempDir dir;
  const std::string points = write_points(dir);
  const auto gmm = run_cmcl("compress " + points + " --method gmm --k 3 -o " + dir.file("g.csv"));
  ASSERT_EQ(gmm.exit_code, 0) << gmm.err;
  EXPECT_EQ(nlohmann::json::parse(gmm.out)["n_out"], 3);
  // Compress++ sends the largest power of two not above --k.
  const auto halvings = run_cmcl("compress " + points + " --method compresspp --k 3 -o " + dir.file("c.csv"));
  ASSERT_EQ(halvings.exit_code, 0) << halvings.err;
  EXPECT_EQ(nlohmann::json::parse(halvings.out)["n_out"], 2);
  const auto fixed = run_cmcl("compress " + points + " --method naive --k 3 -o " + dir.file("n.csv"));
  EXPECT_EQ(fixed.exit_code, 2);
  EXPECT_NE(fixed.err.find("decides its own output size"), std::string::npos) << fixed.err;
  const auto unknown = run_cmcl("compress " + points + " --method mcl -o " + dir.file("m.csv"));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("gmm"), std::string::npos) << unknown.err;  // the message lists the methods
  const auto help = run_cmcl("compress --help");
  for (const auto method : localization::MethodId::all()) {
    if (method.is_mcl()) continue;
    EXPECT_NE(help.out.find(std::string(method.info()->summary)), std::string::npos) << method.name();
  }
}

}  // namespace
}  // namespace cmcl::apps
