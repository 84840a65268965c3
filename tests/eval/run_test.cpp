// The single run path: live and replayed runs agree, one summary feeds metrics.json and the
// results rows under the same names, evaluations score every delocalized or informed robot.

#include "cmcl/core/input_error.hpp"
#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/results_table.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "scenario_fixtures.hpp"
#include "temp_dir.hpp"

namespace cmcl::eval {
namespace {

RunSpec spec_of(const scenarios::Scenario& scenario, localization::MethodId method) {
  RunSpec spec;
  spec.scenario = scenario;
  spec.methods = {method};
  spec.particles = 800;
  return spec;
}

TEST(Run, ReplayOfTheRecordedLogGivesTheLiveOutcome) {
  testing::TempDir dir;
  const auto method = localization::MethodId::of<localization::CompressPP>();
  auto live_spec = spec_of(testing::two_robots_env1(3, 20.0), method);
  live_spec.record_log = dir.file("events.log");
  eval::Run live(live_spec);
  const RunOutcome a = live.execute().front();
  auto replay_spec = spec_of(testing::two_robots_env1(3, 20.0), method);
  replay_spec.replay_log = dir.file("events.log");
  eval::Run replay(replay_spec);
  EXPECT_EQ(replay.seed(), 3u);  // the log's seed
  const RunOutcome b = replay.execute().front();
  ASSERT_EQ(a.robots.size(), 2u);
  ASSERT_FALSE(a.exchanges.empty());
  EXPECT_EQ(summary_json(a.robots[1]).dump(), summary_json(b.robots[1]).dump());
  EXPECT_EQ(a.exchanges.size(), b.exchanges.size());
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(a.estimates[r].size(), b.estimates[r].size());
    for (std::size_t k = 0; k < a.estimates[r].size(); ++k) EXPECT_EQ(a.estimates[r][k].pose.x, b.estimates[r][k].pose.x);
  }
}

TEST(Run, SavedSenderBeliefsAreTheParticlesEachMessageWasCompressedFrom) {
  testing::TempDir dir;
  auto spec = spec_of(testing::two_robots_env1(3, 20.0), localization::MethodId::of<localization::KMeans>());
  const RunOutcome plain = eval::Run(spec).execute().front();
  spec.keep_sender_beliefs = true;
  eval::Run run(spec);
  const RunOutcome kept = run.execute().front();
  ASSERT_FALSE(kept.exchanges.empty());
  ASSERT_EQ(kept.exchanges.size(), plain.exchanges.size());
  EXPECT_EQ(summary_json(kept.robots[1]).dump(), summary_json(plain.robots[1]).dump());  // keeping changes nothing
  const auto& first = kept.exchanges[0];
  ASSERT_TRUE(first.sender_belief);
  EXPECT_EQ(first.sender_belief->size(), 800u);
  write_run_folder(dir.path(), run, kept, "rev");
  const std::string csv = testing::file_bytes(dir.path() / "beliefs" / "message_0.csv");
  EXPECT_EQ(csv.rfind("# sender A receiver B sent_s ", 0), 0u) << csv.substr(0, 80);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2 + 800);
}

TEST(Run, SimulationOnlyRecordsTruthAndDetections) {
  auto spec = spec_of(testing::two_robots_env1(3, 10.0), {});
  spec.localize = false;
  eval::Run run(spec);
  EXPECT_EQ(run.runner(), nullptr);
  const RunOutcome out = run.execute().front();
  EXPECT_TRUE(out.robots.empty());
  ASSERT_EQ(out.ground_truth.size(), 2u);
  EXPECT_EQ(out.ground_truth[0].size(), 101u);  // 10 Hz for 10 s, both ends
  EXPECT_FALSE(out.detections.empty());
}

TEST(Run, OneSummaryFeedsMetricsJsonAndResultsRowsByTheSameNames) {
  eval::Run run(spec_of(testing::two_robots_env1(4, 15.0), localization::MethodId::of<localization::Thinning>()));
  const RunOutcome out = run.execute().front();
  const auto metrics = metrics_json(run, out, "test");
  const std::string header = results_csv_header();
  for (const auto& field : summary_fields()) {
    EXPECT_TRUE(metrics[field.timing ? "timing_ms" : "robots"]["B"].contains(std::string(field.name))) << field.name;
    EXPECT_NE(("," + header + ",").find("," + std::string(field.name) + ","), std::string::npos) << field.name;
  }
  // A row written and parsed back is the same row.
  const EvaluationResult r{{"file", "s", "env1", run.spec().methods.front(), 0, {}, 0}, out.seed, out.robots[1], 1.5, "rev"};
  const auto back = parse_results_csv(header + "\n" + results_csv_row(r) + "\n", "results.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(results_csv_row(back[0]), results_csv_row(r));
  EXPECT_EQ(metrics["robots"]["B"]["success"].get<bool>(), out.robots[1].metrics.success);
  EXPECT_EQ(metrics["robots"]["B"]["bytes_total"].get<std::size_t>(), out.robots[1].bytes_total);
}

/// The counts of a particles_per_second text.
std::vector<std::size_t> counts_of(const std::string& text) {
  std::vector<std::size_t> out;
  std::istringstream in(text);
  for (std::size_t n; in >> n;) out.push_back(n);
  return out;
}

TEST(Run, ParticlesPerSecondFollowTheCountFromT0) {
  auto scenario = testing::two_robots_env1(4, 20.0);
  const auto method = localization::MethodId::of<localization::Thinning>();
  const RobotSummary fixed = eval::Run(spec_of(scenario, method)).execute().front().robots[1];
  const auto every = counts_of(fixed.particles_per_second);
  ASSERT_FALSE(every.empty());
  // One count per second from t0 (here 0) to the last update (the robots stop before 20 s), the
  // run's 800 particles throughout.
  EXPECT_EQ(fixed.metrics.t0_s, 0.0);
  EXPECT_GE(every.size(), 10u);
  EXPECT_LE(every.size(), 21u);
  for (const std::size_t n : every) EXPECT_EQ(n, 800u);
  // With KLD-sampling the counts move within its bounds, and the peak and mean agree with them.
  scenario.compute.kld.enabled = true;
  const RobotSummary kld = eval::Run(spec_of(scenario, method)).execute().front().robots[1];
  const auto adapted = counts_of(kld.particles_per_second);
  ASSERT_EQ(adapted.size(), every.size());
  for (const std::size_t n : adapted) {
    EXPECT_GE(n, 500u);
    EXPECT_LE(n, kld.particles_peak);
  }
  EXPECT_LT(*std::min_element(adapted.begin(), adapted.end()), 800u);
}

TEST(Run, AResultsRowWithUnreadableParticleCountsIsRejectedByColumn) {
  eval::Run run(spec_of(testing::two_robots_env1(4, 5.0), localization::MethodId::of<localization::Thinning>()));
  const RunOutcome out = run.execute().front();
  EvaluationResult r{{"file", "s", "env1", run.spec().methods.front(), 0, {}, 0}, out.seed, out.robots[1], 1.5, "rev"};
  for (const std::string bad : {"500;600", "-5 10", "5e2"}) {
    r.summary.particles_per_second = bad;
    const std::string row = results_csv_row(r);
    try {
      parse_results_csv(results_csv_header() + "\n" + row + "\n", "results.csv");
      ADD_FAILURE() << bad << " was read";
    } catch (const cmcl::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("particles_per_second"), std::string::npos) << e.what();
    }
  }
}

TEST(Run, NetworkSummaryCountsFatesLoadAndQueueDelay) {
  std::vector<sim::ExchangeRecord> exchanges(3);
  exchanges[0].bytes = 1000, exchanges[0].sent_s = 0.0, exchanges[0].transmit_start_s = 0.0, exchanges[0].delivered_s = 1.0;
  exchanges[1].bytes = 500, exchanges[1].sent_s = 0.2, exchanges[1].transmit_start_s = 1.0, exchanges[1].fate = sim::Fate::kLost;
  exchanges[2].bytes = 700, exchanges[2].sent_s = 0.4, exchanges[2].fate = sim::Fate::kStale;
  const auto j = network_json(summarize_network(exchanges, 10.0, 0.0));
  EXPECT_EQ(j["messages"], 3);
  EXPECT_EQ(j["delivered"], 1);
  EXPECT_EQ(j["lost"], 1);
  EXPECT_EQ(j["stale"], 1);
  EXPECT_EQ(j["bytes_sent"], 1500);  // a lost message took the link, a stale one did not
  EXPECT_DOUBLE_EQ(j["mean_load_bps"].get<double>(), 1200.0);
  EXPECT_DOUBLE_EQ(j["peak_load_bps"].get<double>(), 8000.0);  // the second starting at 0
  EXPECT_DOUBLE_EQ(j["queue_delay_s_max"].get<double>(), 0.8);
  EXPECT_TRUE(network_json(summarize_network({}, 10.0, 0.0))["queue_delay_s_median"].is_null());
  // On a 4000 bit/s link the first message's 8000 bits take 2 s: the peak second carries 4000.
  exchanges[1].transmit_start_s = 2.0;
  EXPECT_DOUBLE_EQ(network_json(summarize_network(exchanges, 10.0, 4000.0))["peak_load_bps"].get<double>(), 4000.0);
}

TEST(Run, AnObserverTooUnsureOfItselfDoesNotSend) {
  const auto method = localization::MethodId::of<localization::Thinning>();
  auto scenario = testing::two_robots_env1(3, 20.0);
  const RunOutcome always = eval::Run(spec_of(scenario, method)).execute().front();
  ASSERT_FALSE(always.exchanges.empty());
  // A tracking A's belief spreads about 0.1 m: a limit far above it changes nothing ...
  scenario.exchange.max_sender_spread_m = 50.0;
  const RunOutcome loose = eval::Run(spec_of(scenario, method)).execute().front();
  EXPECT_EQ(summary_json(loose.robots[1]).dump(), summary_json(always.robots[1]).dump());
  // ... and one far below it keeps every message back, MCL's would-be t0 included.
  scenario.exchange.max_sender_spread_m = 0.001;
  const RunOutcome strict = eval::Run(spec_of(scenario, method)).execute().front();
  EXPECT_TRUE(strict.exchanges.empty());
  EXPECT_FALSE(strict.robots[1].received_message);
  const RunOutcome mcl = eval::Run(spec_of(scenario, localization::MethodId())).execute().front();
  EXPECT_FALSE(mcl.robots[1].received_message);
}

TEST(Run, EvaluationScoresEveryDelocalizedOrInformedRobot) {
  testing::TempDir dir;
  const std::string file = dir.file("three.yaml"), log = dir.file("three.log");
  auto three = testing::three_robots_env1();
  three.particles = 800;
  scenarios::save_scenario(three, file);
  record_log(file, log);
  const EvaluationTask task{file, "three", "env1", localization::MethodId::of<localization::Thinning>(), 0, {}, 0};
  const auto rows = evaluate(task, log, "rev");
  // B is delocalized; A and C track but receive messages from the others.
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) EXPECT_TRUE(r.summary.received_message) << r.summary.robot;
  // Results do not depend on the filters' thread count.
  const auto threaded = evaluate(task, log, "rev", 2);
  ASSERT_EQ(threaded.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(results_csv_row(without_timing(rows[i])), results_csv_row(without_timing(threaded[i])));
  }
}

TEST(Run, AUnitOfMethodsGivesTheRowsOfEachMethodAlone) {
  // Three robots that all send and receive, over a lossy, bandwidth-limited channel: every
  // filter forks, at different times per method, and the channel stream matters.
  testing::TempDir dir;
  const std::string file = dir.file("three.yaml"), log = dir.file("three.log");
  auto three = testing::three_robots_env1();
  three.particles = 600;
  three.channel.drop_probability = 0.2;
  three.channel.bandwidth_bps = 20000.0;
  scenarios::save_scenario(three, file);
  record_log(file, log);
  const auto row_text = [](const EvaluationResult& r) { return results_csv_row(without_timing(r)); };
  std::vector<EvaluationTask> unit;
  for (const auto method : localization::MethodId::all()) unit.push_back({file, "three", "env1", method, 1, {}, 0});
  const auto together = evaluate_unit(unit, log, "rev");
  ASSERT_EQ(together.size(), unit.size());
  for (std::size_t m = 0; m < unit.size(); ++m) {
    const auto alone = evaluate(unit[m], log, "rev");
    ASSERT_EQ(together[m].size(), alone.size()) << unit[m].key();
    ASSERT_FALSE(alone.empty()) << unit[m].key();
    for (std::size_t i = 0; i < alone.size(); ++i) EXPECT_EQ(row_text(together[m][i]), row_text(alone[i])) << unit[m].key();
  }
  // Any subset, in any order, gives the same rows.
  const std::vector<EvaluationTask> pair{unit.back(), unit.front()};
  const auto both = evaluate_unit(pair, log, "rev");
  for (std::size_t i = 0; i < both[0].size(); ++i) EXPECT_EQ(row_text(both[0][i]), row_text(together.back()[i]));
  for (std::size_t i = 0; i < both[1].size(); ++i) EXPECT_EQ(row_text(both[1][i]), row_text(together.front()[i]));
}

TEST(Run, ShardsKeepEvaluationUnitsWhole) {
  const std::string dir = std::string(CMCL_SOURCE_DIR) + "/scenarios/suites/paper/env3/";
  const std::vector<std::string> files{dir + "env3_00.yaml", dir + "env3_01.yaml"};
  const std::vector<localization::MethodId> methods{localization::MethodId{}, localization::MethodId::of<localization::Thinning>()};
  const auto all = make_tasks(files, methods, 3, false, 0, 1);
  ASSERT_EQ(all.size(), 12u);
  ASSERT_EQ(evaluation_units(all).size(), 6u);
  std::set<std::string> seen;
  for (int shard = 0; shard < 4; ++shard) {
    for (const auto& unit : evaluation_units(make_tasks(files, methods, 3, false, shard, 4))) {
      EXPECT_EQ(unit.size(), methods.size());  // every method of a (scenario, repeat) in the same shard
      for (const auto& t : unit) EXPECT_TRUE(seen.insert(t.key()).second) << t.key();
    }
  }
  EXPECT_EQ(seen.size(), all.size());
}

}  // namespace
}  // namespace cmcl::eval
