#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/recorder.hpp"
#include "cmcl/sim/simulation.hpp"
#include "scenario_fixtures.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace cmcl::sim {
namespace {

/// Serializes every event into text with full precision, to compare streams exactly.
class Transcript final : public EventSink {
 public:
  void on_ground_truth(std::int64_t step, int robot, const localization::Pose2& p) override {
    out_ << "G" << step << " " << robot << " " << bits(p.x) << bits(p.y) << bits(p.theta) << "\n";
  }
  void on_odometry(std::int64_t step, int robot, const localization::Pose2& p) override {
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

TEST(Simulation, EventLogReplaysTheSameStream) {
  const auto scenario = testing::two_robots_env1(9, 8.0);
  const SimWorld world(scenario);
  testing::TempDir dir;
  Transcript live;
  {
    Simulation sim(world, 9);
    EventLogWriter log(dir.file("events.log"), {1, 60, 9, {"A", "B"}});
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

TEST(EventLog, CorruptOrTruncatedLogsAreRejected) {
  const auto scenario = testing::two_robots_env1(2, 1.0);
  const SimWorld world(scenario);
  testing::TempDir dir;
  {
    Simulation sim(world, 2);
    EventLogWriter log(dir.file("events.log"), {1, 60, 2, {"A", "B"}});
    sim.run(log);
    log.close();
  }
  std::ifstream in(dir.file("events.log"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto attempt = [&](const std::string& data) {
    std::ofstream(dir.file("bad.log"), std::ios::binary) << data;
    Transcript sink;
    EventLogReader reader(dir.file("bad.log"));
    reader.replay(sink);
  };
  EXPECT_THROW(attempt(bytes.substr(0, bytes.size() - 3)), LogError);
  EXPECT_THROW(attempt("not a log at all"), LogError);
  std::string wrong_version = bytes;
  wrong_version[8] = 9;
  EXPECT_THROW(attempt(wrong_version), LogError);
  std::string bad_record = bytes;
  bad_record[bytes.size() - 9] = 42;  // the last record's type byte (step end: 1 + 8 bytes)
  EXPECT_THROW(attempt(bad_record), LogError);
  EXPECT_THROW(attempt(""), LogError);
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
