#include "cmcl/report/fidelity.hpp"
#include "cmcl/report/tables.hpp"
#include "cmcl/report/report.hpp"
#include "cmcl/eval/results_table.hpp"
#include "cmcl/report/teams.hpp"

#include "cmcl/report/resources.hpp"
#include "cmcl/core/input_error.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cmcl::report {
namespace {

TEST(WilsonInterval, MatchesTheClosedFormAndItsKnownValues) {
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 5e-5);  // symmetric about 1/2
  EXPECT_NEAR(half.hi, 0.7634, 5e-5);
  const Interval eight = wilson_interval(8, 10);
  EXPECT_NEAR(eight.lo, 0.4902, 5e-5);
  EXPECT_NEAR(eight.hi, 0.9433, 5e-5);
  // No success in n runs: [0, z^2 / (n + z^2)]; all successes mirror it.
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const Interval none = wilson_interval(0, 17), all = wilson_interval(17, 17);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, z2 / (17.0 + z2), 1e-12);
  EXPECT_NEAR(all.lo, 1.0 - none.hi, 1e-12);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).lo));
  // Many runs: close to the normal approximation p +- z sqrt(p (1 - p) / n).
  const Interval big = wilson_interval(500, 1000);
  EXPECT_NEAR(big.hi - big.lo, 2.0 * 1.959963984540054 * std::sqrt(0.25 / 1000.0), 5e-4);
}

TEST(McNemar, ExactTwoSidedBinomialTails) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 6), 2.0 / 64.0);             // 2 P(X <= 0), X ~ B(6, 1/2)
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);  // (1 + 10) / 2^10, twice
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(9, 1), mcnemar_exact_p(1, 9));
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(5, 5), 1.0);  // capped at 1
  EXPECT_LT(mcnemar_exact_p(100, 160), 0.001);   // large n stays finite
}

TEST(Holm, StepDownAdjustment) {
  const std::vector<double> p{0.01, 0.04, 0.03, 0.5};
  const auto adjusted = holm_adjust(p);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.04);  // 4 x 0.01
  EXPECT_DOUBLE_EQ(adjusted[2], 0.09);  // 3 x 0.03
  EXPECT_DOUBLE_EQ(adjusted[1], 0.09);  // max(2 x 0.04, 0.09): monotone
  EXPECT_DOUBLE_EQ(adjusted[3], 0.5);
}

TEST(Bootstrap, SeededIntervalAroundTheMean) {
  std::vector<int> d(100, 0);
  for (int i = 0; i < 30; ++i) d[static_cast<std::size_t>(i)] = 1;
  for (int i = 30; i < 40; ++i) d[static_cast<std::size_t>(i)] = -1;  // mean 0.2
  const Interval a = bootstrap_mean_interval(d, 7), b = bootstrap_mean_interval(d, 7);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 0.2);
  EXPECT_GT(a.hi, 0.2);
  // Close to the normal interval 0.2 +- 1.96 sd / sqrt(n), sd^2 = 0.4 - 0.04.
  EXPECT_NEAR(a.hi - a.lo, 2.0 * 1.96 * std::sqrt(0.36 / 100.0), 0.03);
}

TEST(Bootstrap, ResamplingClustersWidensTheIntervalOfCorrelatedUnits) {
  std::vector<int> d(100, 0);
  for (int i = 0; i < 30; ++i) d[static_cast<std::size_t>(i)] = 1;
  std::vector<std::vector<int>> singletons, blocks(10);
  for (const int v : d) singletons.push_back({v});
  // Singletons are the units' own bootstrap, draw for draw.
  const Interval units = bootstrap_mean_interval(d, 3), one_each = cluster_bootstrap_mean_interval(singletons, 3);
  EXPECT_EQ(units.lo, one_each.lo);
  EXPECT_EQ(units.hi, one_each.hi);
  // Ten identical units per cluster: ten clusters' worth of information, an interval about sqrt(10) wider.
  for (std::size_t i = 0; i < d.size(); ++i) blocks[i / 10].push_back(d[i]);
  const Interval clustered = cluster_bootstrap_mean_interval(blocks, 3);
  EXPECT_LT(clustered.lo, 0.3);
  EXPECT_GT(clustered.hi, 0.3);
  EXPECT_NEAR((clustered.hi - clustered.lo) / (units.hi - units.lo), std::sqrt(10.0), 1.0);
  EXPECT_TRUE(std::isnan(cluster_bootstrap_mean_interval(std::span<const std::vector<int>>(), 3).lo));
  // Real-valued units give the same interval as the integers they equal.
  std::vector<std::vector<double>> real_blocks;
  for (const auto& b : blocks) real_blocks.emplace_back(b.begin(), b.end());
  const Interval real = cluster_bootstrap_mean_interval(real_blocks, 3);
  EXPECT_EQ(real.lo, clustered.lo);
  EXPECT_EQ(real.hi, clustered.hi);
}

/// A scored robot's row at a budget: `messages` of `bytes` each with `elements` elements, each
/// compressed in 2 ms and fused in 1 ms.
eval::EvaluationResult row(const char* method, const char* budget, int repeat, bool success, std::size_t messages, std::size_t bytes,
                           double elements) {
  eval::EvaluationResult r;
  r.task.scenario = "s";
  r.task.environment = "env1";
  r.task.method = *localization::MethodId::parse(method);
  r.task.repeat = repeat;
  r.task.point = {{"budget", budget}};
  r.summary.robot = "B";
  r.summary.metrics.success = success;
  r.summary.exchanges = messages;
  r.summary.bytes_total = messages * bytes;
  r.summary.elements_per_message = elements;
  r.summary.compress_ms_total = 2.0 * static_cast<double>(messages);
  r.summary.fuse_ms_total = 1.0 * static_cast<double>(messages);
  r.summary.update_ms_median = 5.0;
  r.summary.particles_mean = 500.0 + 100.0 * repeat;
  return r;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AgainstReport, EachMethodAgainstItselfOnTheSharedUnits) {
  // Thinning succeeds in 8 of 10 repeats here and in 2 of them in the reference; K-means alike in
  // both; the reference's one unit more (repeat 10) is left out.
  std::vector<eval::EvaluationResult> here, reference;
  for (int r = 0; r < 10; ++r) {
    here.push_back(row("thinning", "8", r, r < 8, 1, 100, 8));
    reference.push_back(row("thinning", "8", r, r < 2, 1, 100, 8));
    here.push_back(row("kmeans", "8", r, r % 2 == 0, 1, 100, 8));
    reference.push_back(row("kmeans", "8", r, r % 2 == 0, 1, 100, 8));
  }
  reference.push_back(row("thinning", "8", 10, true, 1, 100, 8));
  const std::string table = against_markdown(here, reference, "REF");
  EXPECT_NE(table.find("## Against REF"), std::string::npos) << table;
  // 6 units discordant one way: McNemar p = 2 / 2^6, Holm over the two methods doubles it.
  EXPECT_NE(table.find("| thinning | 10 | 80.0% [49-94] | 20.0% [6-51] | +60.0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 6 | 0 | 0.0313 | 0.0625 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| kmeans | 10 | 50.0% [24-76] | 50.0% [24-76] | +0.0 |"), std::string::npos) << table;
}

TEST(FidelityReport, TruthMassThinningLawAndPairedDifferences) {
  // Thinning keeps the truth in 3 of 4 single messages (w = 0.5, K = 2: expected 3 of 4);
  // Compress++ keeps 0.1 more mass than thinning on every unit and succeeds once more.
  std::vector<eval::EvaluationResult> results;
  for (int r = 0; r < 4; ++r) {
    for (const char* m : {"thinning", "compresspp", "mcl"}) {
      auto x = row(m, "2", r, std::string(m) == "compresspp" || r == 0, std::string(m) == "mcl" ? 0 : 1, 100, 2);
      x.task.scenario = "s" + std::to_string(r);
      x.task.environment = "w50";
      if (std::string(m) != "mcl") {
        x.summary.sender_truth_mass = 0.5;
        x.summary.message_truth_mass = std::string(m) == "thinning" ? (r < 3 ? 0.5 : 0.0) : (r < 3 ? 0.6 : 0.1);
        x.summary.message_mmd = 0.2;
        x.summary.receiver_truth_mass_1s = 0.3;
      }
      results.push_back(x);
    }
  }
  ASSERT_TRUE(has_fidelity(results));
  const std::string md = fidelity_markdown(results);
  EXPECT_NE(md.find("| thinning | 0.375 of 0.500, MMD 0.200 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| compresspp | 0.475 of 0.500, MMD 0.200 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| w50 | budget=2 | 4 | 3 | 3.0 ["), std::string::npos) << md;
  EXPECT_NE(md.find("| w50 | budget=2 | thinning | 4 | 0.1000 [0.1000, 0.1000] | 0.0000 [0.0000, 0.0000] | 75.0 ["), std::string::npos)
      << md;
  EXPECT_FALSE(fidelity_figure(results).empty());
  EXPECT_FALSE(fidelity_success_figure(results).empty());
  results.erase(std::remove_if(results.begin(), results.end(), [](const auto& r) { return r.summary.message_truth_mass.has_value(); }),
                results.end());
  EXPECT_FALSE(has_fidelity(results));
}

TEST(ResourceReport, SweepTablesCostAndFiguresPerPoint) {
  const std::vector<eval::EvaluationResult> results = {
      row("thinning", "8", 0, true, 2, 96, 8),      row("thinning", "8", 1, false, 2, 96, 8),    row("thinning", "64", 0, true, 4, 544, 64),
      row("thinning", "64", 1, true, 4, 544, 64),   row("compresspp", "8", 0, false, 1, 96, 8),  row("compresspp", "8", 1, false, 1, 96, 8),
      row("compresspp", "64", 0, true, 3, 544, 64), row("compresspp", "64", 1, true, 1, 544, 64)};
  const std::string sweep = sweep_markdown(results);
  // Success 1 of 2 with Wilson's [9-91]; bytes and compute per message received: 96 B, 2 + 1 ms.
  // Then the filter's update, the median of the runs' medians, and its particles, the runs' mean.
  EXPECT_NE(sweep.find("| budget=8 | thinning | 2 | 50.0% | [9-91] | 96 | 8.0 | 3.00 | 5.00 | 550 |"), std::string::npos) << sweep;
  EXPECT_NE(sweep.find("| budget=64 | compresspp | 2 | 100.0% | [34-100] | 544 | 64.0 | 3.00 |"), std::string::npos) << sweep;
  EXPECT_LT(sweep.find("| budget=8 |"), sweep.find("| budget=64 |"));  // points in the order of their values
  EXPECT_LT(sweep.find("\n## budget=8\n"), sweep.find("\n## budget=64\n"));
  EXPECT_NE(sweep.find("\n### Success rate"), std::string::npos);  // each point's table one level down
  const std::string cost = cost_markdown(results);
  EXPECT_NE(cost.find("| compresspp | 6 | 2.00 / 1.00 | 5.00 |"), std::string::npos) << cost;
  EXPECT_NE(cost.find("32.2 / 2.5"), std::string::npos) << cost;  // the paper's Table IV beside it

  testing::TempDir dir;
  eval::write_results_csv(results, dir.path().string());
  const auto written = write_report(results, dir.path().string());
  EXPECT_EQ(written.size(), 5u);
  for (const char* f : {"results.csv", "sweep.md", "cost.md", "pareto.png", "cost.png", "compute.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "table.md"));
  const std::string csv = read(dir.path() / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), eval::results_csv_header({"budget"}));
  EXPECT_EQ(eval::parse_results_csv(csv, "results.csv").size(), results.size());
  EXPECT_EQ(eval::parse_results_csv(csv, "results.csv")[2].task.point, (eval::SweepPoint{{"budget", "64"}}));
  // The report drawn again from results.csv alone is the same.
  testing::TempDir again;
  std::filesystem::copy_file(dir.path() / "results.csv", again.path() / "results.csv");
  write_report(read_results(again.path().string()), again.path().string());
  for (const char* f : {"sweep.md", "cost.md"}) EXPECT_EQ(read(again.path() / f), read(dir.path() / f)) << f;

  // One point: the usual tables. Rows with different settings keys are not one report.
  testing::TempDir single;
  const std::vector<eval::EvaluationResult> one(results.begin() + 2, results.begin() + 4);
  write_report(one, single.path().string());
  EXPECT_TRUE(std::filesystem::exists(single.path() / "table.md"));
  EXPECT_FALSE(std::filesystem::exists(single.path() / "sweep.md"));
  auto mixed = results;
  mixed[0].task.point = {{"reciprocal_alpha", "0"}};
  EXPECT_THROW(eval::write_results_csv(mixed, single.path().string()), cmcl::InputError);
}

/// A delocalized robot's row of a team run of `robots` robots over a network of `bandwidth` bit/s.
eval::EvaluationResult team_row(const char* method, const char* bandwidth, int repeat, const char* robot, std::size_t robots, bool success,
                                double load_bps) {
  eval::EvaluationResult r = row(method, "8", repeat, success, 1, 100, 8);
  r.task.scenario = "team" + std::to_string(robots);
  r.task.point = {{"channel.bandwidth_bps", bandwidth}};
  r.summary.robot = robot;
  r.summary.delocalized_at_s = 0.5;
  r.summary.team_robots = robots;
  r.summary.network_bytes = 2000;
  r.summary.network_dropped = 3;
  r.summary.network_load_bps = load_bps;
  r.summary.queue_delay_max_s = 1.25 * repeat;
  return r;
}

TEST(TeamReport, ATeamSucceedsWhenEveryDelocalizedRobotIsLocalized) {
  std::vector<eval::EvaluationResult> results = {
      // Two runs of four robots: C and D are delocalized; both localized in repeat 0 only.
      team_row("thinning", "20000", 0, "C", 4, true, 800), team_row("thinning", "20000", 0, "D", 4, true, 800),
      team_row("thinning", "20000", 1, "C", 4, true, 1200), team_row("thinning", "20000", 1, "D", 4, false, 1200),
      // A tracking robot that received a message is a row too, but not one of the team.
      team_row("thinning", "20000", 1, "A", 4, false, 1200), team_row("thinning", "1000", 0, "C", 4, false, 300),
      team_row("thinning", "1000", 0, "D", 4, false, 300)};
  results[4].summary.delocalized_at_s.reset();
  EXPECT_TRUE(has_teams(results));
  const std::string md = team_markdown(results);
  // 3 of 4 robots, 1 of 2 teams; mean load 1 kbit/s, 2 kB and 3 dropped per run, longest delay 1.25 s.
  EXPECT_NE(md.find("| 4 | channel.bandwidth_bps=20000 | thinning | 2 | 4 | 75.0% [30-95] | 50.0% [9-91] | 1.00 | 2.0 | 3.00 | 1.250 |"),
            std::string::npos)
      << md;
  EXPECT_LT(md.find("bandwidth_bps=1000 |"), md.find("bandwidth_bps=20000 |"));  // points by value
  testing::TempDir dir;
  write_report(results, dir.path().string());
  for (const char* f : {"team.md", "team_size.png", "team_channel_bandwidth_bps.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  // The paper's pairs are no team: one delocalized robot of two.
  EXPECT_FALSE(has_teams({row("thinning", "8", 0, true, 2, 96, 8)}));
}

}  // namespace
}  // namespace cmcl::report
