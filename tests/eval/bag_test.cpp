// Runs as ROS 2 bags: a run recorded into a bag and run again from it gives the event-log replay's
// outcome to the bit; a recording of other robots runs through a topic map, from MCAP or sqlite3;
// bad topics, types, clocks and bytes are input errors naming the file and the record.

#include "cmcl/core/input_error.hpp"
#include "cmcl/eval/bag_recording.hpp"
#include "cmcl/eval/bag_replay.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/ros/messages.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <fstream>

#include "bag_files.hpp"
#include "scenario_fixtures.hpp"
#include "temp_dir.hpp"

namespace cmcl::eval {
namespace {

const auto kMethod = localization::MethodId::of<localization::CompressPP>();

RunSpec spec_of(const scenarios::Scenario& scenario) {
  RunSpec spec;
  spec.scenario = scenario;
  spec.methods = {kMethod};
  spec.particles = 800;
  return spec;
}

/// Records `scenario` live into dir/events.log and dir/run.mcap.
RunOutcome record(const scenarios::Scenario& scenario, const testing::TempDir& dir) {
  auto spec = spec_of(scenario);
  spec.record_log = dir.file("events.log");
  eval::Run run(spec);
  BagRecorder bag(dir.path(), run, "test");
  const RunOutcome out = run.execute({&bag}).front();
  bag.close();
  return out;
}

RunOutcome from_bag(const BagInput& in, localization::MethodId method = kMethod) {
  RunSpec spec;
  spec.scenario = in.scenario;
  spec.map = in.map;
  spec.replay_events = in.events;
  spec.seed = in.seed;
  spec.particles = in.particles.value_or(800);
  spec.methods = {method};
  return eval::Run(spec).execute().front();
}

void expect_same(const RunOutcome& a, const RunOutcome& b) {
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t r = 0; r < a.robots.size(); ++r) {
    EXPECT_EQ(summary_json(a.robots[r]).dump(), summary_json(b.robots[r]).dump());
    ASSERT_EQ(a.estimates[r].size(), b.estimates[r].size());
    for (std::size_t k = 0; k < a.estimates[r].size(); ++k) {
      const Pose2 &p = a.estimates[r][k].pose, &q = b.estimates[r][k].pose;
      ASSERT_TRUE(std::bit_cast<std::uint64_t>(p.x) == std::bit_cast<std::uint64_t>(q.x) &&
                  std::bit_cast<std::uint64_t>(p.y) == std::bit_cast<std::uint64_t>(q.y) &&
                  std::bit_cast<std::uint64_t>(p.theta) == std::bit_cast<std::uint64_t>(q.theta))
          << "robot " << r << " sample " << k;
    }
  }
  ASSERT_EQ(a.exchanges.size(), b.exchanges.size());
  for (std::size_t k = 0; k < a.exchanges.size(); ++k) EXPECT_EQ(a.exchanges[k].fidelity.message_mmd, b.exchanges[k].fidelity.message_mmd);
}

TEST(Bag, ARunFromItsBagIsTheReplayOfItsLog) {
  testing::TempDir dir;
  const auto scenario = testing::two_robots_env1(3, 20.0);
  record(scenario, dir);
  auto replay_spec = spec_of(scenario);
  replay_spec.replay_log = dir.file("events.log");
  const RunOutcome replayed = eval::Run(replay_spec).execute().front();
  ASSERT_FALSE(replayed.exchanges.empty());
  const BagInput in = read_bag_input(dir.file("run.mcap"), std::nullopt, std::nullopt);
  EXPECT_EQ(in.seed, 3u);
  EXPECT_EQ(in.particles, 800);
  EXPECT_EQ(in.method, kMethod);
  EXPECT_EQ(scenarios::scenario_fingerprint(in.scenario), scenarios::scenario_fingerprint(scenario));
  expect_same(replayed, from_bag(in));
  // And with another method, as an event log would be replayed with it.
  const auto kmeans = localization::MethodId::of<localization::KMeans>();
  auto kmeans_spec = spec_of(scenario);
  kmeans_spec.replay_log = dir.file("events.log"), kmeans_spec.methods = {kmeans};
  const RunOutcome a = eval::Run(kmeans_spec).execute().front(), b = from_bag(in, kmeans);
  EXPECT_EQ(summary_json(a.robots[1]).dump(), summary_json(b.robots[1]).dump());
}

TEST(Bag, CarriesAMapThatIsNotBundled) {
  testing::TempDir dir;
  auto scenario = scenarios::load_scenario(std::string(CMCL_TEST_DATA_DIR) + "/scenarios/valid/own_map.yaml");
  scenario.duration_s = 8.0;
  record(scenario, dir);
  auto replay_spec = spec_of(scenario);
  replay_spec.replay_log = dir.file("events.log");
  const BagInput in = read_bag_input(dir.file("run.mcap"), std::nullopt, std::nullopt);
  EXPECT_EQ(in.map->grid.cells, eval::Run(replay_spec).world().map().grid.cells);
  expect_same(eval::Run(replay_spec).execute().front(), from_bag(in));
}

using testing::BagRecord;
using testing::write_db3;
using testing::write_mcap;

/// A cmcl bag as another robot would have recorded it: its own topic names, stamps from a wall
/// clock, the truth as nav_msgs/Odometry from a motion-capture system, the detections of B by A
/// as points in A's base frame (or in the paper's implementation's layout).
std::vector<BagRecord> as_foreign(const std::string& cmcl_bag, bool indexed_detections) {
  const std::int64_t epoch = std::int64_t{1700000000} * 1000000000;
  std::vector<BagRecord> out;
  const auto shifted = [&](ros::Header h) {
    h.stamp = ros::time_from_ns(ros::to_ns(h.stamp) + epoch);
    return h;
  };
  for (const auto& m : ros::read_bag(cmcl_bag).messages) {
    const std::int64_t t = m.time_ns + epoch;
    const std::string robot = m.topic.substr(1, m.topic.find('/', 1) - 1) == "A" ? "/alpha" : "/beta";
    if (m.topic.ends_with("/scan")) {
      auto scan = ros::decode<ros::LaserScan>(m.data);
      scan.header = shifted(scan.header);
      out.push_back({robot + "/base_scan", std::string(ros::LaserScan::kType), t, ros::encode(scan)});
    } else if (m.topic.ends_with("/odom")) {
      auto odom = ros::decode<ros::Odometry>(m.data);
      odom.header = shifted(odom.header);
      out.push_back({robot + "/odometry", std::string(ros::Odometry::kType), t, ros::encode(odom)});
    } else if (m.topic.ends_with("/ground_truth")) {
      const auto truth = ros::decode<ros::PoseStamped>(m.data);
      ros::Odometry mocap;
      mocap.header = shifted(truth.header), mocap.pose = truth.pose;
      out.push_back({robot + "/mocap", std::string(ros::Odometry::kType), t, ros::encode(mocap)});
    } else if (m.topic.ends_with("/detections")) {
      const auto d = ros::decode<ros::RobotDetection>(m.data);
      if (indexed_detections) {
        ros::IndexedRobotDetection authors{shifted(d.header), 0, 1, {d.position, {}}, 1};
        out.push_back({robot + "/detected", std::string(ros::IndexedRobotDetection::kType), t, ros::encode(authors)});
      } else {
        out.push_back({robot + "/seen_beta", std::string(ros::PointStamped::kType), t,
                       ros::encode(ros::PointStamped{shifted(d.header), d.position})});
      }
    }
  }
  return out;
}

std::string topic_map(const testing::TempDir& dir, const std::string& detections, const std::string& name = "topics.yaml") {
  return dir.write(name,
                   "steps_per_second: 60\nrobots:\n"
                   "  - {name: alpha, scan: /alpha/base_scan, odom: /alpha/odometry, ground_truth: /alpha/mocap, filter: tracking,\n"
                   "     detections: [" +
                       detections +
                       "]}\n"
                       "  - {name: beta, scan: /beta/base_scan, odom: /beta/odometry, ground_truth: /beta/mocap}\n");
}

TEST(Bag, ARecordingOfOtherRobotsRunsThroughATopicMap) {
  testing::TempDir dir;
  const auto scenario = testing::two_robots_env1(3, 10.0);
  const RunOutcome live = record(scenario, dir);
  const auto foreign = as_foreign(dir.file("run.mcap"), false);
  write_mcap(dir.file("foreign.mcap"), foreign);
  write_db3(dir.file("foreign.db3"), foreign);
  const std::string topics = topic_map(dir, "{topic: /alpha/seen_beta, target: beta}");
  const BagInput in = read_bag_input(dir.file("foreign.mcap"), topics, scenario.map_path);
  EXPECT_FALSE(in.seed.has_value());
  ASSERT_EQ(in.scenario.robots.size(), 2u);
  EXPECT_EQ(in.scenario.robots[0].name, "alpha");
  EXPECT_EQ(in.scenario.robots[1].filter_init, scenarios::FilterInit::kGlobal);
  EXPECT_EQ(in.scenario.robots[0].lidar.beams, scenario.robots[0].lidar.beams);
  const RunOutcome mcap = from_bag(in);
  // The truth comes through as it was recorded, shifted to the recording's start.
  ASSERT_EQ(mcap.ground_truth[1].size(), live.ground_truth[1].size());
  for (std::size_t k = 0; k < live.ground_truth[1].size(); ++k) EXPECT_EQ(mcap.ground_truth[1][k].pose.x, live.ground_truth[1][k].pose.x);
  EXPECT_EQ(mcap.estimates[1].size(), live.estimates[1].size());
  EXPECT_FALSE(mcap.exchanges.empty());  // the points became detections, and messages were sent
  // The same recording from sqlite3, and with the paper's implementation's detections.
  expect_same(mcap, from_bag(read_bag_input(dir.file("foreign.db3"), topics, scenario.map_path)));
  write_mcap(dir.file("indexed.mcap"), as_foreign(dir.file("run.mcap"), true));
  const RunOutcome indexed =
      from_bag(read_bag_input(dir.file("indexed.mcap"), topic_map(dir, "{topic: /alpha/detected}"), scenario.map_path));
  EXPECT_EQ(indexed.exchanges.size(), mcap.exchanges.size());
}

TEST(Bag, ARobotWithoutGroundTruthRunsWithoutItsMetrics) {
  testing::TempDir dir;
  const auto scenario = testing::two_robots_env1(3, 10.0);
  record(scenario, dir);
  auto foreign = as_foreign(dir.file("run.mcap"), false);
  std::erase_if(foreign, [](const BagRecord& m) { return m.topic == "/beta/mocap"; });
  write_mcap(dir.file("no_truth.mcap"), foreign);
  const std::string topics =
      dir.write("topics.yaml",
                "robots:\n"
                "  - {name: alpha, scan: /alpha/base_scan, odom: /alpha/odometry, ground_truth: /alpha/mocap, filter: tracking,\n"
                "     detections: [{topic: /alpha/seen_beta, target: beta}]}\n"
                "  - {name: beta, scan: /beta/base_scan, odom: /beta/odometry}\n");
  const BagInput in = read_bag_input(dir.file("no_truth.mcap"), topics, scenario.map_path);
  RunSpec spec;
  spec.scenario = in.scenario, spec.map = in.map, spec.replay_events = in.events, spec.methods = {kMethod}, spec.particles = 800;
  eval::Run run(spec);
  const RunOutcome out = run.execute().front();
  ASSERT_EQ(out.robots.size(), 2u);
  EXPECT_TRUE(out.robots[0].truth_known);
  EXPECT_FALSE(out.robots[1].truth_known);
  const auto beta = summary_json(out.robots[1]);
  EXPECT_TRUE(beta["success"].is_null() && beta["ate_position_m"].is_null() && beta["final_position_error_m"].is_null());
  EXPECT_FALSE(summary_json(out.robots[0])["success"].is_null());
  EXPECT_GT(beta["exchanges"].get<int>(), 0);  // beta still received and fused A's messages
  for (const auto& e : out.exchanges) {
    EXPECT_FALSE(e.fidelity.sender_truth_mass || e.fidelity.receiver_after) << "the truth of a robot without it was measured";
  }
  EXPECT_EQ(out.estimates[1].size(), out.estimates[0].size());
  std::filesystem::create_directories(dir.path() / "folder");
  write_run_folder(dir.path() / "folder", run, out, "test");
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "folder" / "alpha_gt.tum"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "folder" / "beta_gt.tum"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "folder" / "beta_est.tum"));
  // Tracking needs a start: the ground truth's, or the topic map's.
  const std::string tracking =
      dir.write("tracking.yaml", "robots:\n  - {name: beta, scan: /beta/base_scan, odom: /beta/odometry, filter: tracking}\n");
  EXPECT_THROW(read_bag_input(dir.file("no_truth.mcap"), tracking, scenario.map_path), InputError);
  const std::string started = dir.write(
      "started.yaml", "robots:\n  - {name: beta, scan: /beta/base_scan, odom: /beta/odometry, filter: tracking, start: [0.5, -1, 1.57]}\n");
  EXPECT_EQ(read_bag_input(dir.file("no_truth.mcap"), started, scenario.map_path).scenario.robots[0].start.x, 0.5);
}

TEST(Bag, BadTopicsTypesClocksAndBytesAreInputErrors) {
  testing::TempDir dir;
  const auto scenario = testing::two_robots_env1(3, 6.0);
  record(scenario, dir);
  auto foreign = as_foreign(dir.file("run.mcap"), false);
  const auto refused = [&](const std::vector<BagRecord>& messages, const std::string& topics, const std::string& part) {
    write_mcap(dir.file("bad.mcap"), messages);
    try {
      read_bag_input(dir.file("bad.mcap"), topics, scenario.map_path);
      ADD_FAILURE() << "accepted; expected: " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  const std::string good_topics = topic_map(dir, "{topic: /alpha/seen_beta, target: beta}");
  refused(foreign, dir.write("t1.yaml", "robots:\n  - {name: alpha, scan: /nope, odom: /alpha/odometry, ground_truth: /alpha/mocap}\n"),
          "robots[0].scan: no topic /nope in");
  refused(foreign,
          dir.write("t2.yaml", "robots:\n  - {name: alpha, scan: /alpha/odometry, odom: /alpha/odometry, ground_truth: /alpha/mocap}\n"),
          "has messages of type 'nav_msgs/msg/Odometry', expected sensor_msgs/msg/LaserScan");
  refused(foreign, dir.write("t3.yaml", "robots:\n  - {name: alpha, odom: /alpha/odometry, ground_truth: /alpha/mocap}\n"),
          "robots[0].scan: missing");
  refused(foreign, dir.write("t4.yaml", "robots:\n  - {name: alpha, scan: /alpha/base_scan, odom: /alpha/odometry, start: [1, 2]}\n"),
          "robots[0].start: expected [x, y, theta]");
  refused(foreign, topic_map(dir, "{topic: /alpha/seen_beta}", "nameless.yaml"), "carries no robot names: give its target");
  auto jumped = foreign;
  for (auto& m : jumped) {
    if (m.topic == "/beta/odometry" && m.time_ns > std::int64_t{1700000003} * 1000000000) {
      auto odom = ros::decode<ros::Odometry>(m.data);
      odom.header.stamp.sec -= 2;
      m.data = ros::encode(odom);
      break;
    }
  }
  refused(jumped, good_topics, "clock jump");
  auto cut = foreign;
  for (auto& m : cut) {
    if (m.topic == "/alpha/base_scan") {
      m.data.resize(m.data.size() / 2);
      break;
    }
  }
  refused(cut, good_topics, "/alpha/base_scan: not a sensor_msgs/msg/LaserScan");
  try {
    read_bag_input(dir.file("run.mcap"), good_topics, std::nullopt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs --map"), std::string::npos);
  }
  write_mcap(dir.file("plain.mcap"), foreign);
  try {
    read_bag_input(dir.file("plain.mcap"), std::nullopt, std::nullopt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a bag that cmcl wrote"), std::string::npos);
  }
}

}  // namespace
}  // namespace cmcl::eval
