#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/recorder.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/robots/lidar.hpp"
#include "cmcl/world/distance_field.hpp"
#include "cmcl/world/geometry.hpp"
#include "cmcl/sim/simulation.hpp"
#include "scenario_fixtures.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <fstream>
#include <sstream>

namespace cmcl::sim {
namespace {

/// Serializes every event into text with full precision, to compare streams exactly.
class Transcript final : public EventSink {
 public:
  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override {
    out_ << "G" << step << " " << robot << " " << bits(p.x) << bits(p.y) << bits(p.theta) << "\n";
  }
  void on_odometry(std::int64_t step, int robot, const Pose2& p) override {
    out_ << "O" << step << " " << robot << " " << bits(p.x) << bits(p.y) << bits(p.theta) << "\n";
  }
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override {
    out_ << "S" << step << " " << robot;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) out_ << " " << bits(scan.ranges_m[i]) << int(scan.hit[i]);
    out_ << "\n";
  }
  void on_detection(std::int64_t step, const Detection& d) override {
    ++detections;
    out_ << "D" << step << " " << d.observer << d.target << bits(d.measurement.range_m) << bits(d.measurement.bearing_rad) << "\n";
  }
  void on_step_end(std::int64_t step) override { out_ << "E" << step << "\n"; }
  std::string str() const { return out_.str(); }
  int detections = 0;

 private:
  template <class T>
  static std::string bits(T v) {
    std::ostringstream s;
    s.precision(17);
    s << v << ",";
    return s.str();
  }
  std::ostringstream out_;
};

std::string run_transcript(const scenarios::Scenario& scenario, std::uint64_t seed, int* detections = nullptr) {
  const SimWorld world(scenario);
  Simulation sim(world, seed);
  Transcript t;
  sim.run(t);
  if (detections) *detections = t.detections;
  return t.str();
}

TEST(Simulation, RobotsReachTheirGoalsAndASeesB) {
  const auto scenario = testing::two_robots_env1();
  const SimWorld world(scenario);
  Simulation sim(world, scenario.seed);
  Transcript t;
  sim.run(t);
  EXPECT_TRUE(sim.follower(0).done());
  EXPECT_TRUE(sim.follower(1).done());
  EXPECT_LT(sim.time_s(), scenario.duration_s);
  EXPECT_LT((sim.true_pose(0).translation() - scenario.robots[0].goals.back()).norm(), 0.2);
  EXPECT_LT((sim.true_pose(1).translation() - scenario.robots[1].goals.back()).norm(), 0.2);
  EXPECT_GE(t.detections, 3);
}

TEST(Simulation, SameSeedSameEventsDifferentSeedSameGroundTruth) {
  const auto scenario = testing::two_robots_env1(5, 12.0);
  const std::string a = run_transcript(scenario, 5);
  const std::string b = run_transcript(scenario, 5);
  const std::string c = run_transcript(scenario, 6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  const auto ground_truth = [](const std::string& text) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
      if (line[0] == 'G') out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(ground_truth(a), ground_truth(c));
}

LogHeader header_of(const scenarios::Scenario& scenario, std::uint64_t seed) {
  LogHeader h{2, static_cast<std::uint32_t>(scenario.steps_per_second), seed, 0, {}, {}};
  for (const auto& r : scenario.robots) {
    h.robot_names.push_back(r.name);
    h.beams.push_back(static_cast<std::uint32_t>(r.lidar.beams));
  }
  return h;
}

TEST(Simulation, EventLogReplaysTheSameStream) {
  const auto scenario = testing::two_robots_env1(9, 8.0);
  const SimWorld world(scenario);
  testing::TempDir dir;
  Transcript live;
  {
    Simulation sim(world, 9);
    EventLogWriter log(dir.file("events.log"), header_of(scenario, 9));
    FanOut both({&live, &log});
    sim.run(both);
    log.close();
  }
  const EventLogReader reader(dir.file("events.log"));
  EXPECT_EQ(reader.header().seed, 9u);
  EXPECT_EQ(reader.header().robot_names, (std::vector<std::string>{"A", "B"}));
  Transcript replayed;
  reader.replay(replayed);
  EXPECT_EQ(live.str(), replayed.str());
}

/// Every event of a run, kept for counting.
struct Events final : public EventSink {
  std::vector<std::pair<int, robots::Scan>> scans;
  std::vector<std::pair<int, Pose2>> truth, odometry;
  std::vector<Detection> detections;
  void on_ground_truth(std::int64_t, int robot, const Pose2& p) override { truth.emplace_back(robot, p); }
  void on_odometry(std::int64_t, int robot, const Pose2& p) override { odometry.emplace_back(robot, p); }
  void on_scan(std::int64_t, int robot, const robots::Scan& scan) override { scans.emplace_back(robot, scan); }
  void on_detection(std::int64_t, const Detection& d) override { detections.push_back(d); }
  void on_step_end(std::int64_t) override {}
  /// Path length of robot 0's poses in `poses`.
  static double path_length(const std::vector<std::pair<int, Pose2>>& poses) {
    double length = 0.0;
    const Pose2* previous = nullptr;
    for (const auto& [robot, p] : poses) {
      if (robot != 0) continue;
      if (previous) length += (p.translation() - previous->translation()).norm();
      previous = &p;
    }
    return length;
  }
};

Events run_events(const scenarios::Scenario& scenario) {
  const SimWorld world(scenario);
  Simulation sim(world, scenario.seed);
  Events events;
  sim.run(events);
  return events;
}

/// A's sensors with faults, in a seeded run: each shows in the recorded events, against the same
/// run without them (the physics, and so the ground truth, do not depend on the sensors).
TEST(Simulation, SensorFaultsShowInTheRecordedEvents) {
  const auto clean = testing::two_robots_env1(13, 20.0);
  auto faulty = clean;
  robots::LidarConfig& lidar = faulty.robots[0].lidar;
  lidar.faults.dropout_probability = 0.1;
  faulty.robots[0].odometry.alpha = {0.0, 0.0, 0.0};
  faulty.robots[0].odometry.faults.scale_error = {0.1, 0.1, 0.0};
  faulty.robots[0].camera.faults.miss_probability = 1.0;  // every detection of A is a phantom
  faulty.robots[0].camera.faults.false_detection_rate_hz = 1.0;
  const Events a = run_events(clean), b = run_events(faulty);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  ASSERT_EQ(a.truth.size(), b.truth.size());
  // Dropout: of the clean run's returns, about 10 % lost, the rest read the same.
  double returns = 0, dropped = 0;
  for (std::size_t k = 0; k < a.scans.size(); ++k) {
    if (a.scans[k].first != 0) {
      EXPECT_EQ(a.scans[k].second.ranges_m, b.scans[k].second.ranges_m);  // B's LiDAR is as before
      continue;
    }
    for (std::size_t i = 0; i < a.scans[k].second.hit.size(); ++i) {
      if (!a.scans[k].second.hit[i]) continue;
      ++returns;
      if (!b.scans[k].second.hit[i]) {
        ++dropped;
      } else {
        EXPECT_EQ(b.scans[k].second.ranges_m[i], a.scans[k].second.ranges_m[i]);
      }
    }
  }
  ASSERT_GT(returns, 10000);
  EXPECT_NEAR(dropped / returns, 0.1, 4.5 * std::sqrt(0.1 * 0.9 / returns));
  // Odometry scale: A's odometry path is 1.1 times its true path.
  const double true_length = Events::path_length(b.truth);
  ASSERT_GT(true_length, 4.0);
  EXPECT_NEAR(Events::path_length(b.odometry) / true_length, 1.1, 1e-9);
  // Phantoms only: one in five camera frames (5 Hz, 1 Hz of phantoms), of B, the only other robot.
  const double frames = std::floor(static_cast<double>(b.truth.size() / 2 - 1) / 12.0) + 1;  // 60 steps/s, a frame every 12
  EXPECT_GT(a.detections.size(), 3u);
  for (const Detection& d : b.detections) EXPECT_EQ(d.target, 1);
  EXPECT_NEAR(static_cast<double>(b.detections.size()), 0.2 * frames, 4.5 * std::sqrt(frames * 0.2 * 0.8));
}

TEST(Simulation, ABlockedSectorHasNoReturnsAndFaultyRunsReplayIdentically) {
  auto scenario = testing::two_robots_env1(14, 8.0);
  robots::LidarConfig& lidar = scenario.robots[0].lidar;
  lidar.faults.blocked_sectors = {{150.0, 210.0}};
  lidar.noise_rel = 0.01;
  lidar.faults.max_range_probability = 0.02;
  lidar.faults.short_return_probability = 0.05;
  scenario.robots[0].camera.faults.miss_probability = 0.5;
  scenario.robots[0].camera.faults.false_detection_rate_hz = 0.5;
  scenario.robots[0].odometry.faults.scale_error = {0.02, -0.01, 0.03};
  const SimWorld world(scenario);
  testing::TempDir dir;
  Transcript live;
  Events events;
  {
    Simulation sim(world, 14);
    EventLogWriter log(dir.file("events.log"), header_of(scenario, 14));
    FanOut all({&live, &log, &events});
    sim.run(all);
    log.close();
  }
  int in_sector = 0;
  for (const auto& [robot, scan] : events.scans) {
    if (robot != 0) continue;
    for (std::size_t i = 0; i < scan.hit.size(); ++i) {
      const double angle = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
      if (!robots::in_sector(lidar.faults.blocked_sectors[0], angle)) continue;
      ++in_sector;
      EXPECT_EQ(scan.hit[i], 0);
    }
  }
  EXPECT_GT(in_sector, 1000);
  Transcript replayed;
  EventLogReader(dir.file("events.log")).replay(replayed);
  EXPECT_EQ(live.str(), replayed.str());
  EXPECT_EQ(live.str(), run_transcript(scenario, 14));
}

/// A box the map lacks, 1 m north of A's start: A's LiDAR sees it, the filters' map does not.
TEST(Simulation, UnmappedObjectsAreInTheScansButNotInTheMap) {
  auto scenario = testing::two_robots_env1(15, 2.0);
  const auto ranges_north = [](const scenarios::Scenario& s) {
    const SimWorld world(s);
    Simulation sim(world, s.seed);
    Events events;
    sim.run(events);
    const robots::Scan& first = events.scans.front().second;  // robot A at (-6, 2), heading 0
    return first
        .ranges_m[static_cast<std::size_t>(std::lround((0.5 * std::numbers::pi - first.angle_min_rad) / first.angle_increment_rad))];
  };
  const float without = ranges_north(scenario);
  scenario.world.objects = {{{-6.3, 2.8}, {-5.7, 2.8}, {-5.7, 3.2}, {-6.3, 3.2}}};
  const float with = ranges_north(scenario);
  EXPECT_NEAR(with, 0.8, 0.05);
  EXPECT_GT(without, 1.2f);
  // The map the filters get: nothing near the box's face.
  const auto grid = world::load_map(scenario.map_path).grid;
  EXPECT_GT(world::compute_distance_field(grid).at(grid.cell_at({-6.0, 2.8})), 0.5f);
}

TEST(Simulation, ClutterIsPlacedAwayFromTheWaysAndTheSameForASeed) {
  auto scenario = testing::two_robots_env1(16, 5.0);
  scenario.world.clutter = {12, 0.2, 0.5, 0.6};
  const SimWorld a(scenario), b(scenario);
  ASSERT_EQ(a.unmapped_objects().size(), 12u);
  EXPECT_EQ(a.unmapped_objects(), b.unmapped_objects());
  const auto& grid = a.map().grid;
  for (const auto& box : a.unmapped_objects()) {
    ASSERT_EQ(box.size(), 4u);
    const Eigen::Vector2d centre = 0.25 * (box[0] + box[1] + box[2] + box[3]);
    EXPECT_EQ(grid.at(grid.cell_at(centre)), world::Cell::kFree);
    const double r = 0.5 * (box[2] - box[0]).norm();
    for (std::size_t k = 0; k < scenario.robots.size(); ++k) {
      EXPECT_GE(world::distance_to_polyline(centre, a.planned_paths()[k], false), r + 0.6 - 1e-9);
      EXPECT_GE((centre - scenario.robots[k].start.translation()).norm(), r + 0.6 - 1e-9);
    }
  }
  auto other = scenario;
  other.seed = 17;
  EXPECT_NE(SimWorld(other).unmapped_objects(), a.unmapped_objects());
  other.world.clutter.clearance_m = 30.0;  // no room that far from the ways
  EXPECT_THROW(SimWorld{other}, cmcl::InputError);
}

TEST(Simulation, ConstructionErrorMovesTheBuiltWallsNotTheMap) {
  auto scenario = testing::two_robots_env1(18, 2.0);
  const auto first_scan = [](const scenarios::Scenario& s) { return run_events(s).scans.front().second.ranges_m; };
  const auto clean = first_scan(scenario);
  scenario.world.wall_offset_sigma_m = 0.05;
  const auto moved = first_scan(scenario);
  double sum = 0.0;
  for (std::size_t i = 0; i < clean.size(); ++i) sum += std::abs(static_cast<double>(moved[i]) - clean[i]);
  EXPECT_GT(sum / static_cast<double>(clean.size()), 0.005);  // same noise stream: the walls moved
  EXPECT_LT(sum / static_cast<double>(clean.size()), 0.5);
  const SimWorld a(scenario), b(scenario);
  ASSERT_TRUE(a.built_walls().has_value());
  ASSERT_TRUE(a.map().vector.has_value());
  EXPECT_EQ(a.built_walls()->shapes.front().points, b.built_walls()->shapes.front().points);
  EXPECT_NE(a.built_walls()->shapes.front().points, a.map().vector->shapes.front().points);  // the map stays
  EXPECT_FALSE(SimWorld(testing::two_robots_env1(18, 2.0)).built_walls().has_value());
}

/// A square of the world cut away where A's nearest return was: that beam now reaches farther,
/// while the filters' map keeps the wall.
TEST(Simulation, RemovedPartsOfTheMapAreNotBuilt) {
  auto scenario = testing::two_robots_env1(24, 1.0);
  const robots::Scan clean = run_events(scenario).scans.front().second;
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < clean.ranges_m.size(); ++i) {
    if (clean.hit[i] && clean.ranges_m[i] < clean.ranges_m[nearest]) nearest = i;
  }
  const double angle = clean.angle_min_rad + static_cast<double>(nearest) * clean.angle_increment_rad;
  const Eigen::Vector2d hit =
      scenario.robots[0].start.translation() + clean.ranges_m[nearest] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  scenario.world.removed = {{hit + Eigen::Vector2d(-0.5, -0.5), hit + Eigen::Vector2d(0.5, -0.5), hit + Eigen::Vector2d(0.5, 0.5),
                             hit + Eigen::Vector2d(-0.5, 0.5)}};
  const robots::Scan cut = run_events(scenario).scans.front().second;
  EXPECT_GT(cut.ranges_m[nearest], clean.ranges_m[nearest] + 0.4);
  const SimWorld world(scenario);
  ASSERT_TRUE(world.built_walls().has_value());
  EXPECT_NE(world.built_walls()->shapes.size(), world.map().vector->shapes.size());  // a wall cut in two, or a shape left out
  EXPECT_FALSE(SimWorld(testing::two_robots_env1(24, 1.0)).built_walls().has_value());
}

/// A and B drive towards each other for a metre each, B 4 m ahead of A at the start.
scenarios::Scenario facing_pair() {
  auto s = testing::three_robots_env1(21, 3.0);
  s.robots.pop_back();
  s.robots[0].goals = {{-5.0, 2.0}};
  s.robots[0].drive.max_wait_s = 100.0;
  s.robots[1].start = {-2.0, 2.0, std::numbers::pi};
  s.robots[1].goals = {{-3.0, 2.0}};
  return s;
}

scenarios::WalkerSpec standing_walker(const Eigen::Vector2d& at) {
  scenarios::WalkerSpec w;
  w.speed_mps = 0.001;
  w.path = {at - Eigen::Vector2d(0.0, 0.005), at + Eigen::Vector2d(0.0, 0.005)};
  return w;
}

TEST(Simulation, WalkersAreSeenHideRobotsAndAreYieldedTo) {
  auto scenario = facing_pair();
  const Events clear = run_events(scenario);
  scenario.world.walkers = {standing_walker({-4.0, 2.0})};
  const Events blocked = run_events(scenario);
  const auto ahead = [](const robots::Scan& scan) {
    return scan.ranges_m[static_cast<std::size_t>(std::lround(-scan.angle_min_rad / scan.angle_increment_rad))];
  };
  EXPECT_GT(ahead(clear.scans.front().second), 3.5f);  // B's body at about 3.8 m
  EXPECT_NEAR(ahead(blocked.scans.front().second), 1.75, 0.05);
  const auto seen_by_a = [](const Events& e) {
    return std::count_if(e.detections.begin(), e.detections.end(), [](const Detection& d) { return d.observer == 0; });
  };
  EXPECT_GE(seen_by_a(clear), 10);
  EXPECT_EQ(seen_by_a(blocked), 0);

  // A drives east through where a walker stands: without it A passes, with it A waits in front.
  auto drive = testing::two_robots_env1(22, 8.0);
  drive.robots[0].drive.max_wait_s = 100.0;
  const auto final_x = [](const scenarios::Scenario& s) {
    const SimWorld world(s);
    Simulation sim(world, s.seed);
    Events events;
    sim.run(events);
    return sim.true_pose(0).x;
  };
  EXPECT_GT(final_x(drive), -3.0);
  drive.world.walkers = {standing_walker({-4.0, 2.0})};
  EXPECT_LT(final_x(drive), -4.0 - 0.5);
}

/// How many robots of the scenario reach their goals before it ends.
int arrivals(const scenarios::Scenario& s) {
  const SimWorld world(s);
  Simulation sim(world, s.seed);
  Events events;
  sim.run(events);
  int arrived = 0;
  for (std::size_t i = 0; i < s.robots.size(); ++i) arrived += sim.follower(static_cast<int>(i)).done();
  return arrived;
}

TEST(Simulation, EightRobotsInOneCorridorPassEachOtherByKeepingRight) {
  // Head on, two files of four meet in a corridor where two robots fit only side by side.
  EXPECT_EQ(arrivals(testing::corridor_traffic(0.3)), 8);
  // Without keeping right the files push against each other until the run ends.
  EXPECT_LT(arrivals(testing::corridor_traffic(0.0)), 8);
}

TEST(Simulation, WalkersFollowTheirLoopsAndRunsReplayIdentically) {
  auto scenario = testing::two_robots_env1(23, 4.0);
  scenarios::WalkerSpec walker;
  walker.speed_mps = 0.5;
  walker.path = {{-4.0, 1.5}, {-4.0, 2.5}};
  scenario.world.walkers = {walker};
  const SimWorld world(scenario);
  EXPECT_DOUBLE_EQ(world.walker_routes()[0].loop_length_m(), 2.0);
  const WalkerRoute& route = world.walker_routes()[0];
  EXPECT_TRUE(route.at(1.5).isApprox(Eigen::Vector2d(-4.0, 2.0)));  // on the way back
  EXPECT_TRUE(route.at(2.5).isApprox(Eigen::Vector2d(-4.0, 2.0)));  // wrapped: 0.5 m out
  EXPECT_DOUBLE_EQ(route.advance(1.9, {}, 0.5), 0.1 + 0.05);        // wraps: 1.9 + 0.25 - 2
  // At s = 0.1 the walker is at (-4, 1.6), walking north: it waits for a robot ahead, not behind.
  const std::vector<Eigen::Vector2d> ahead{{-4.0, 2.2}}, behind{{-4.0, 1.2}};
  EXPECT_EQ(route.advance(0.1, ahead, 0.5), 0.1);
  EXPECT_DOUBLE_EQ(route.advance(0.1, behind, 0.5), 0.35);
  Simulation sim(world, 23);
  Transcript live;
  testing::TempDir dir;
  {
    EventLogWriter log(dir.file("events.log"), header_of(scenario, 23));
    FanOut both({&live, &log});
    sim.start(both);
    for (int step = 0; step < 150; ++step) sim.step(both);
    EXPECT_LT((sim.walker_position(0) - route.at(0.5 * sim.time_s())).norm(), 1e-4);  // no robot in its way
    EXPECT_GT((sim.walker_position(0) - walker.path.front()).norm(), 0.5);
    while (sim.step(both)) {
    }
    log.close();
  }
  Transcript replayed;
  EventLogReader(dir.file("events.log")).replay(replayed);
  EXPECT_EQ(live.str(), replayed.str());
  EXPECT_EQ(live.str(), run_transcript(scenario, 23));
}

TEST(EventLog, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the check value of CRC-32/ISO-HDLC
  EXPECT_EQ(crc32(""), 0u);
}

/// A short recorded log's bytes, and a way to try others.
class EventLogBytes : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto scenario = testing::two_robots_env1(2, 1.0);
    const SimWorld world(scenario);
    {
      Simulation sim(world, 2);
      EventLogWriter log(dir_.file("events.log"), header_of(scenario, 2));
      sim.run(log);
      log.close();
    }
    bytes_ = testing::file_bytes(dir_.file("events.log"));
  }
  /// The reader's message for `data`, or "" when it accepts them.
  std::string problem(const std::string& data) const {
    std::ofstream(dir_.file("bad.log"), std::ios::binary) << data;
    try {
      EventLogReader reader(dir_.file("bad.log"));
      return "";
    } catch (const LogError& e) {
      return e.what();
    }
  }
  /// A log written by hand: robots "A" and "B" of 3 beams each, the events of `write`, then the end.
  template <class Write>
  std::string handmade(Write write) const {
    {
      EventLogWriter log(dir_.file("handmade.log"), {2, 60, 1, 0, {"A", "B"}, {3, 3}});
      write(log);
      log.close();
    }
    return testing::file_bytes(dir_.file("handmade.log"));
  }

  testing::TempDir dir_;
  std::string bytes_;
};

TEST_F(EventLogBytes, EveryFlippedBitAndEveryCutIsRejected) {
  ASSERT_EQ(problem(bytes_), "");
  const std::size_t stride = std::max<std::size_t>(1, bytes_.size() / 3000);
  for (std::size_t at = 0; at < bytes_.size(); at += stride) {
    std::string flipped = bytes_;
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (at % 8)));
    EXPECT_NE(problem(flipped), "") << "bit flipped at byte " << at;
  }
  for (const std::size_t keep :
       {std::size_t{0}, std::size_t{7}, std::size_t{40}, bytes_.size() / 2, bytes_.size() - 9, bytes_.size() - 1}) {
    EXPECT_NE(problem(bytes_.substr(0, keep)), "") << "cut at " << keep;
  }
  EXPECT_NE(problem(bytes_ + '\0'), "");
  EXPECT_NE(problem("not a log at all"), "");
}

TEST_F(EventLogBytes, RecordsThatCannotComeFromTheSimulatorAreRejected) {
  const Pose2 ok{1.0, 2.0, 0.5};
  robots::Scan scan;
  scan.angle_min_rad = -3.14;
  scan.angle_increment_rad = 0.1;
  scan.range_max_m = 12.0;
  scan.ranges_m = {1.0f, 2.0f, 12.0f};
  scan.hit = {1, 1, 0};
  const auto valid = [&](EventLogWriter& log) {
    log.on_ground_truth(0, 0, ok);
    log.on_scan(0, 0, scan);
    log.on_detection(0, {0, 1, {2.0, 0.1}});
    log.on_step_end(0);
  };
  EXPECT_EQ(problem(handmade(valid)), "");
  EXPECT_NE(problem(handmade([&](EventLogWriter& log) {
              log.on_ground_truth(0, 0, {std::nan(""), 0.0, 0.0});
              log.on_step_end(0);
            })).find("a pose that is not finite"),
            std::string::npos);
  EXPECT_NE(problem(handmade([&](EventLogWriter& log) {
              log.on_detection(0, {1, 1, {2.0, 0.1}});
              log.on_step_end(0);
            })).find("a robot detecting itself"),
            std::string::npos);
  EXPECT_NE(problem(handmade([&](EventLogWriter& log) { log.on_step_end(1); })).find("step 1, expected 0"), std::string::npos);
  EXPECT_NE(problem(handmade([&](EventLogWriter& log) {
              log.on_step_end(0);
              log.on_step_end(0);
            })).find("step 0, expected 1"),
            std::string::npos);
  robots::Scan wide = scan;
  wide.ranges_m.push_back(1.0f);
  wide.hit.push_back(1);
  EXPECT_NE(problem(handmade([&](EventLogWriter& log) {
              log.on_scan(0, 0, wide);
              log.on_step_end(0);
            })).find("a scan of 4 beams, the header says 3"),
            std::string::npos);
  robots::Scan far = scan;
  far.ranges_m[1] = 13.0f;
  EXPECT_NE(problem(handmade([&](EventLogWriter& log) {
              log.on_scan(0, 0, far);
              log.on_step_end(0);
            })).find("a range outside [0, maximum range]"),
            std::string::npos);
  EXPECT_NE(problem(handmade([](EventLogWriter&) {})).find("a log without steps"), std::string::npos);
}

TEST(Recorder, TumFileHasTenHertzSamples) {
  const auto scenario = testing::two_robots_env1(3, 2.0);
  const SimWorld world(scenario);
  Simulation sim(world, 3);
  GroundTruthRecorder recorder(2, 60);
  sim.run(recorder);
  const auto& a = recorder.trajectory(0);
  ASSERT_EQ(a.size(), 21u);  // 0.0, 0.1, ... 2.0 s
  EXPECT_DOUBLE_EQ(a[5].t_s, 0.5);
  testing::TempDir dir;
  write_tum(dir.file("A.tum"), a);
  std::ifstream in(dir.file("A.tum"));
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "0.000 -6.000000 2.000000 0 0 0 0.000000000 1.000000000");
}

}  // namespace
}  // namespace cmcl::sim
