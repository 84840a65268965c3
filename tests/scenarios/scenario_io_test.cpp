#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/core/input_error.hpp"
#include "temp_dir.hpp"

#include "invalid_corpus.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

namespace cmcl::scenarios {
namespace {

using testing::TempDir;

const std::filesystem::path kData = std::filesystem::path(CMCL_TEST_DATA_DIR) / "scenarios";

std::string valid(const std::string& name) { return (kData / "valid" / name).string(); }

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every field but `file`, doubles bit for bit.
void expect_identical(const Scenario& expected, const Scenario& actual) {
  EXPECT_EQ(actual.name, expected.name);
  EXPECT_EQ(actual.environment, expected.environment);
  EXPECT_EQ(actual.map_path, expected.map_path);
  EXPECT_EQ(actual.seed, expected.seed);
  EXPECT_EQ(actual.duration_s, expected.duration_s);
  EXPECT_EQ(actual.steps_per_second, expected.steps_per_second);
  EXPECT_EQ(actual.particles, expected.particles);
  EXPECT_TRUE(actual.observation == expected.observation);
  EXPECT_TRUE(actual.exchange == expected.exchange);
  EXPECT_TRUE(actual.channel == expected.channel);
  EXPECT_TRUE(actual.world == expected.world);
  ASSERT_EQ(actual.robots.size(), expected.robots.size());
  for (std::size_t i = 0; i < expected.robots.size(); ++i) {
    SCOPED_TRACE("robot " + std::to_string(i));
    const RobotSpec& e = expected.robots[i];
    const RobotSpec& a = actual.robots[i];
    EXPECT_EQ(a.name, e.name);
    EXPECT_EQ(a.start.x, e.start.x);
    EXPECT_EQ(a.start.y, e.start.y);
    EXPECT_EQ(a.start.theta, e.start.theta);
    EXPECT_EQ(a.goals, e.goals);
    EXPECT_EQ(a.body.length_m, e.body.length_m);
    EXPECT_EQ(a.body.width_m, e.body.width_m);
    EXPECT_EQ(a.body.mass_kg, e.body.mass_kg);
    EXPECT_EQ(a.body.max_speed_mps, e.body.max_speed_mps);
    EXPECT_EQ(a.body.max_accel_mps2, e.body.max_accel_mps2);
    EXPECT_EQ(a.body.max_omega_radps, e.body.max_omega_radps);
    EXPECT_EQ(a.body.max_alpha_radps2, e.body.max_alpha_radps2);
    EXPECT_EQ(a.drive.cruise_speed_mps, e.drive.cruise_speed_mps);
    EXPECT_EQ(a.drive.lookahead_m, e.drive.lookahead_m);
    EXPECT_EQ(a.drive.goal_tolerance_m, e.drive.goal_tolerance_m);
    EXPECT_EQ(a.drive.heading_gain, e.drive.heading_gain);
    EXPECT_EQ(a.drive.yield_distance_m, e.drive.yield_distance_m);
    EXPECT_EQ(a.drive.yield_half_angle_rad, e.drive.yield_half_angle_rad);
    EXPECT_EQ(a.drive.max_wait_s, e.drive.max_wait_s);
    EXPECT_EQ(a.drive.clearance_m, e.drive.clearance_m);
    EXPECT_EQ(a.drive.pass_offset_m, e.drive.pass_offset_m);
    EXPECT_EQ(a.lidar.beams, e.lidar.beams);
    EXPECT_EQ(a.lidar.fov_rad, e.lidar.fov_rad);
    EXPECT_EQ(a.lidar.range_max_m, e.lidar.range_max_m);
    EXPECT_EQ(a.lidar.rate_hz, e.lidar.rate_hz);
    EXPECT_EQ(a.lidar.noise_m, e.lidar.noise_m);
    EXPECT_EQ(a.lidar.noise_rel, e.lidar.noise_rel);
    EXPECT_EQ(a.lidar.faults.blocked_sectors, e.lidar.faults.blocked_sectors);
    EXPECT_EQ(a.lidar.faults.dropout_probability, e.lidar.faults.dropout_probability);
    EXPECT_EQ(a.lidar.faults.max_range_probability, e.lidar.faults.max_range_probability);
    EXPECT_EQ(a.lidar.faults.short_return_probability, e.lidar.faults.short_return_probability);
    EXPECT_EQ(a.camera.faults.miss_probability, e.camera.faults.miss_probability);
    EXPECT_EQ(a.camera.faults.false_detection_rate_hz, e.camera.faults.false_detection_rate_hz);
    EXPECT_EQ(a.odometry.faults.scale_error, e.odometry.faults.scale_error);
    EXPECT_EQ(a.camera.fov_rad, e.camera.fov_rad);
    EXPECT_EQ(a.camera.range_max_m, e.camera.range_max_m);
    EXPECT_EQ(a.camera.rate_hz, e.camera.rate_hz);
    EXPECT_EQ(a.camera.noise.sigma_range_rel, e.camera.noise.sigma_range_rel);
    EXPECT_EQ(a.camera.noise.sigma_bearing_rad, e.camera.noise.sigma_bearing_rad);
    EXPECT_EQ(a.odometry.alpha, e.odometry.alpha);
    EXPECT_EQ(a.filter_init, e.filter_init);
    EXPECT_EQ(a.tracking_sigma, e.tracking_sigma);
    ASSERT_EQ(a.prior.size(), e.prior.size());
    for (std::size_t k = 0; k < e.prior.size(); ++k) {
      EXPECT_EQ(a.prior[k].pose.x, e.prior[k].pose.x);
      EXPECT_EQ(a.prior[k].pose.y, e.prior[k].pose.y);
      EXPECT_EQ(a.prior[k].pose.theta, e.prior[k].pose.theta);
      EXPECT_EQ(a.prior[k].weight, e.prior[k].weight);
    }
    EXPECT_EQ(a.camera_enabled, e.camera_enabled);
  }
}

// Every file of tests/data/scenarios/invalid names the message it must produce on its first line
// ("# expect: key: problem"); the message must also start with the file's path and be one line.
TEST(ScenarioIo, InvalidCorpusGivesOneLineMessagesNamingFileAndKey) {
  EXPECT_GE(cmcl::testing::expect_corpus_errors(kData / "invalid", [](const std::string& file) { load_scenario(file); }), 30);
}

TEST(ScenarioIo, ErrorsGiveTheLineOfTheKey) {
  const std::string text =
      "format: cmcl-scenario\nversion: 1\nenvironment: env1\nseed: 1\nduration_s: 10\nrobots:\n"
      "  - name: A\n    start: [-12, 3.5, 0]\n    goals: [[10, 3.5]]\n"
      "  - name: B\n    start: [-13, -7, 0]\n    goals: [[10, 7], [2.025, 0.025]]\n";
  try {
    load_scenario_string(text, "inline.yaml", "");
    FAIL() << "no error";
  } catch (const cmcl::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "inline.yaml:12: robots[1].goals[1]: (2.025, 0.025) is in unknown space");
  }
}

TEST(ScenarioIo, EveryValidFileLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kData / "valid")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const Scenario s = load_scenario(entry.path().string());
    EXPECT_EQ(s.file, entry.path().string());
    EXPECT_TRUE(std::filesystem::is_regular_file(s.map_path)) << s.map_path;
    EXPECT_FALSE(s.robots.empty());
    ++files;
  }
  EXPECT_GE(files, 3);
}

TEST(ScenarioIo, TheDocumentedExampleIsValidAndShowsTheDefaults) {
  const std::string doc = slurp((std::filesystem::path(CMCL_SOURCE_DIR) / "docs" / "scenario-format.md").string());
  const auto begin = doc.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = doc.find("```", begin + 8);
  const Scenario s = load_scenario_string(doc.substr(begin + 8, end - begin - 8), "scenario-format.md", "");
  ASSERT_EQ(s.robots.size(), 1u);
  Scenario expected = s;
  const RobotSpec defaults;
  RobotSpec& robot = expected.robots[0];
  robot.body = defaults.body;
  robot.drive = defaults.drive;
  robot.lidar = defaults.lidar;
  robot.camera = defaults.camera;
  robot.odometry = defaults.odometry;
  robot.tracking_sigma = defaults.tracking_sigma;
  expect_identical(expected, s);
}

TEST(ScenarioIo, ValuesAreReadAsWritten) {
  const Scenario s = load_scenario(valid("env1_two_robots.yaml"));
  EXPECT_EQ(s.name, "env1-pair");
  EXPECT_EQ(s.environment, "env1");
  EXPECT_EQ(s.map_path, world::resolve_map_path("env1"));
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.duration_s, 90.5);
  EXPECT_EQ(s.steps_per_second, 60);
  EXPECT_EQ(s.particles, 5000);
  EXPECT_EQ(particle_count(s), 5000);
  ASSERT_EQ(s.robots.size(), 2u);

  const RobotSpec& a = s.robots[0];
  const RobotSpec defaults;
  EXPECT_EQ(a.name, "A");
  EXPECT_EQ(a.start.x, -12.0);
  EXPECT_EQ(a.start.y, 3.5);
  EXPECT_EQ(a.start.theta, std::numbers::pi / 2);  // start angles are radians
  ASSERT_EQ(a.goals.size(), 2u);
  EXPECT_EQ(a.goals[1], Eigen::Vector2d(-13, -7));
  EXPECT_EQ(a.filter_init, FilterInit::kTracking);
  EXPECT_EQ(a.tracking_sigma, (std::array<double, 3>{0.2, 0.15, 0.1}));
  EXPECT_EQ(a.lidar.beams, 300);
  EXPECT_EQ(a.lidar.fov_rad, 300.0 * std::numbers::pi / 180.0);  // fov_deg: 300
  EXPECT_NEAR(a.lidar.fov_rad, 5.235987755982989, 1e-15);
  EXPECT_EQ(a.lidar.rate_hz, 10);
  EXPECT_EQ(a.lidar.range_max_m, defaults.lidar.range_max_m);
  EXPECT_EQ(a.lidar.noise_m, defaults.lidar.noise_m);
  EXPECT_EQ(a.camera.fov_rad, std::numbers::pi / 2);  // fov_deg: 90
  EXPECT_EQ(a.camera.range_max_m, 8.0);
  EXPECT_EQ(a.camera.rate_hz, 12);
  EXPECT_EQ(a.camera.noise.sigma_range_rel, defaults.camera.noise.sigma_range_rel);
  EXPECT_TRUE(a.camera_enabled);

  const RobotSpec& b = s.robots[1];
  EXPECT_EQ(b.name, "B_2");
  EXPECT_EQ(b.start.theta, -3.0);
  EXPECT_EQ(b.filter_init, FilterInit::kDelocalized);
  EXPECT_EQ(b.body.max_speed_mps, 1.2);
  EXPECT_EQ(b.body.mass_kg, 4.0);
  EXPECT_EQ(b.body.length_m, defaults.body.length_m);
  EXPECT_EQ(b.drive.cruise_speed_mps, 0.6);
  EXPECT_EQ(b.drive.clearance_m, 0.3);
  EXPECT_EQ(b.drive.lookahead_m, defaults.drive.lookahead_m);
  EXPECT_FALSE(b.camera_enabled);
  EXPECT_EQ(b.camera.fov_rad, defaults.camera.fov_rad);
  EXPECT_EQ(b.odometry.alpha, (std::array<double, 3>{0.05, 0.04, 0.0}));
  EXPECT_EQ(b.lidar.beams, defaults.lidar.beams);
}

TEST(ScenarioIo, DefaultsApplyToEveryOmittedKey) {
  const Scenario s = load_scenario(valid("minimal_env3.yaml"));
  EXPECT_EQ(s.name, "minimal_env3");  // the file's stem
  EXPECT_EQ(s.steps_per_second, 60);
  EXPECT_EQ(s.particles, 0);
  EXPECT_EQ(particle_count(s), 2000);
  ASSERT_EQ(s.robots.size(), 1u);
  Scenario expected = s;
  RobotSpec& robot = expected.robots[0];
  const RobotSpec defaults;
  robot.body = defaults.body;
  robot.drive = defaults.drive;
  robot.lidar = defaults.lidar;
  robot.camera = defaults.camera;
  robot.odometry = defaults.odometry;
  robot.filter_init = FilterInit::kGlobal;
  robot.tracking_sigma = defaults.tracking_sigma;
  robot.camera_enabled = true;
  expect_identical(expected, s);

  // The documented defaults written out read back as the structs' defaults, the angles included.
  const std::string text = slurp(valid("minimal_env3.yaml")) +
                           "    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}\n"
                           "    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, "
                           "sigma_bearing_rad: 0.03}\n"
                           "    odometry: {alpha: [0.02, 0.02, 0.03]}\n    filter: global\n";
  expect_identical(expected, load_scenario_string(text, valid("minimal_env3.yaml"), ""));
}

TEST(ScenarioIo, MapPathsAreRelativeToTheScenarioFile) {
  const Scenario s = load_scenario(valid("own_map.yaml"));
  EXPECT_EQ(s.environment, "maps/two_rooms.yaml");
  EXPECT_TRUE(std::filesystem::equivalent(s.map_path, kData / "valid" / "maps" / "two_rooms.yaml"));
  EXPECT_EQ(s.name, "through_the_door");
  EXPECT_EQ(s.seed, 18446744073709551615u);
  EXPECT_EQ(s.steps_per_second, 30);
  EXPECT_EQ(particle_count(s), 10000);
  EXPECT_EQ(s.robots[0].drive.yield_half_angle_rad, std::numbers::pi);

  // The same text from a string: the folder given decides.
  const std::string text = slurp(valid("own_map.yaml"));
  EXPECT_EQ(load_scenario_string(text, "own.yaml", (kData / "valid").string()).map_path, s.map_path);
  TempDir elsewhere;
  EXPECT_THROW(load_scenario_string(text, "own.yaml", elsewhere.path().string()), cmcl::InputError);
}

/// A scenario with a value other than the default in every field of every block.
Scenario unusual_scenario() {
  Scenario s;
  s.name = "round_trip";
  s.group = "lab-runs";
  s.environment = "env1";
  s.map_path = world::resolve_map_path("env1");
  s.seed = 9007199254740993u;  // 2^53 + 1: not a double
  s.duration_s = 77.125;
  s.steps_per_second = 120;
  s.particles = 1234;
  s.observation.z_rand = 0.05;
  s.exchange.max_sender_spread_m = 0.75;
  s.exchange.direction = ExchangeDirection::kMutual;
  s.channel = {.latency_s = 0.02, .drop_probability = 0.1, .bandwidth_bps = 25000, .max_wait_s = 0.5};
  s.world.objects = {{{-1.0, 0.0}, {0.5, 0.0}, {0.5, 0.25}}, {{3.0, 3.0}, {3.5, 3.0}, {3.5, 3.5}, {3.0, 3.5}}};
  s.world.clutter = {7, 0.25, 0.5, 0.75};
  s.world.wall_offset_sigma_m = 0.03;
  s.world.walkers = {{0.3, 0.1 + 0.2, {{0.0, 3.5}, {2.0, 3.5}}}, {0.25, 1.0, {{-1.0, 3.5}, {1.5, 3.5}, {0.5, 3.45}}}};
  RobotSpec a;
  a.name = "obs-1";
  a.start = {-12.0, 3.5, -2.9000000000000004};
  a.goals = {{10.0, 3.5}, {-13.0, -7.0}, {0.1 + 0.2, -3.0}};
  a.body = {0.35, 0.25, 3.7, 1.1, 1.3, 2.5, 5.5};
  a.drive = {0.45, 0.55, 0.2, 2.5, 1.0, 0.7, 3.0, 0.3, 0.2};
  a.lidar.beams = 720;
  a.lidar.fov_rad = degrees_to_radians(270);
  a.lidar.range_max_m = 15.0;
  a.lidar.rate_hz = 8;
  a.lidar.noise_m = 0.02;
  a.camera = {1.2345, 9.0, 4, {0.06, 0.04}, {}};  // no double in degrees converts to exactly 1.2345 rad
  a.lidar.noise_rel = 0.015;
  a.lidar.faults.blocked_sectors = {{150.0, 210.0}, {350.5, 4.0}};
  a.lidar.faults.dropout_probability = 0.01;
  a.lidar.faults.max_range_probability = 0.02;
  a.lidar.faults.short_return_probability = 0.1 + 0.2;
  a.camera.faults.miss_probability = 0.1;
  a.camera.faults.false_detection_rate_hz = 0.5;
  a.odometry.alpha = {0.01, 0.03, 0.05};
  a.odometry.faults.scale_error = {0.01, -0.02, 0.003};
  a.filter_init = FilterInit::kHypotheses;
  a.prior = {{{-12.0, 3.5, 0.1}, 2.0}, {{10.0, 3.5, 0.1 + 0.2}, 0.5}};
  a.tracking_sigma = {0.3, 0.2, 0.1};
  a.camera_enabled = false;
  RobotSpec b;
  b.name = "B";
  b.start = {-13.0, -7.0, 0.0};
  b.goals = {{10.0, 7.0}};
  b.filter_init = FilterInit::kDelocalized;
  b.lidar.fov_rad = 1e-3;
  s.robots = {a, b};
  return s;
}

TEST(ScenarioIo, WriteThenLoadIsIdentical) {
  const Scenario original = unusual_scenario();
  TempDir dir;
  const std::string path = dir.file("round_trip.yaml");
  save_scenario(original, path);
  const Scenario loaded = load_scenario(path);
  EXPECT_EQ(loaded.file, path);
  expect_identical(original, loaded);
  EXPECT_EQ(write_scenario(loaded), write_scenario(original));

  const std::string text = slurp(path);
  EXPECT_NE(text.find("fov_deg: 270,"), std::string::npos) << text;
  EXPECT_NE(text.find("fov_rad: 1.2345,"), std::string::npos) << text;
  EXPECT_NE(text.find("seed: 9007199254740993\n"), std::string::npos) << text;
  EXPECT_NE(text.find("name: round_trip\n"), std::string::npos) << text;
  EXPECT_NE(text.find("blocked_sectors_deg: [[150, 210], [350.5, 4]]"), std::string::npos) << text;
}

TEST(ScenarioIo, DefaultsAreWrittenInFullAndInDegrees) {
  const Scenario s = load_scenario(valid("minimal_env3.yaml"));
  const std::string text = write_scenario(s);
  EXPECT_NE(text.find("lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}"), std::string::npos) << text;
  EXPECT_NE(text.find("camera: {enabled: true, fov_deg: 102,"), std::string::npos) << text;
  EXPECT_EQ(text.find("particles"), std::string::npos) << text;  // 0: the paper's count
  expect_identical(s, load_scenario_string(text, "other.yaml", ""));
}

TEST(ScenarioIo, AnyFieldOfViewRoundTripsExactly) {
  // Many robots per file keep the map loads few: each has two fields of view.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> fov(1e-6, 2.0 * std::numbers::pi);
  int as_degrees = 0;
  int as_radians = 0;
  for (int file = 0; file < 4; ++file) {
    Scenario s;
    s.environment = "maps/two_rooms.yaml";
    s.map_path = (kData / "valid" / "maps" / "two_rooms.yaml").lexically_normal().string();
    s.name = "fov";
    for (int i = 0; i < 200; ++i) {
      RobotSpec r;
      r.name = "r" + std::to_string(i);
      r.start = {1.0, 1.0, 0.0};
      r.goals = {{5.0, 1.0}};
      r.lidar.fov_rad = fov(rng);
      r.camera.fov_rad = i % 10 == 0 ? degrees_to_radians(1.0 + i) : fov(rng);
      s.robots.push_back(r);
    }
    const std::string text = write_scenario(s);
    for (std::size_t at = text.find("fov_deg"); at != std::string::npos; at = text.find("fov_deg", at + 1)) ++as_degrees;
    for (std::size_t at = text.find("fov_rad"); at != std::string::npos; at = text.find("fov_rad", at + 1)) ++as_radians;
    expect_identical(s, load_scenario_string(text, "fov.yaml", (kData / "valid").string()));
  }
  EXPECT_GT(as_degrees, 80);  // some of the random ones, and every whole degree
  EXPECT_GT(as_radians, 80);
}

TEST(ScenarioIo, StringsThatNeedQuotingRoundTrip) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "my maps");
  std::filesystem::copy_file(kData / "valid" / "maps" / "two_rooms.yaml", dir.path() / "my maps" / "two rooms: #1.yaml");
  Scenario s;
  s.name = "quoted";
  s.environment = "my maps/two rooms: #1.yaml";
  s.map_path = dir.file("my maps/two rooms: #1.yaml");
  s.seed = 3;
  RobotSpec r;
  r.name = "-lead";
  r.start = {1.0, 1.0, 0.0};
  r.goals = {{5.0, 1.0}};
  s.robots = {r};
  save_scenario(s, dir.file("quoted.yaml"));
  expect_identical(s, load_scenario(dir.file("quoted.yaml")));
  // Paths that YAML would read as another type or as syntax, written through the emitter.
  for (const char* environment : {"null", "~", "NULL", "true", "1e3", "- x", "#x", "a: b", "'q'", "{x}", "*alias", "&anchor", "!tag", "%x",
                                  "@x", "`x", " lead", "trail ", "\xc3\xa9 \xc3\xbc"}) {
    s.environment = environment;
    EXPECT_EQ(YAML::Load(write_scenario(s))["environment"].as<std::string>(), environment);
  }
}

TEST(ScenarioIo, SettingsAreReadAsIfWrittenInTheFile) {
  const std::string file = (std::filesystem::path(CMCL_SOURCE_DIR) / "scenarios/suites/paper/env1/env1_00.yaml").string();
  const Scenario plain = load_scenario(file);
  ASSERT_EQ(plain.robots.size(), 2u);
  const Scenario set = load_scenario(file, {{"robots[*].lidar.beams", "90"},
                                            {"robots[1].camera.sigma_range_rel", "0.25"},
                                            {"channel.drop_probability", "0.3"},
                                            {"particles", "700"}});
  for (const auto& r : set.robots) EXPECT_EQ(r.lidar.beams, 90) << r.name;
  EXPECT_EQ(set.robots[0].camera.noise.sigma_range_rel, plain.robots[0].camera.noise.sigma_range_rel);
  EXPECT_EQ(set.robots[1].camera.noise.sigma_range_rel, 0.25);
  EXPECT_EQ(set.channel.drop_probability, 0.3);  // the channel block did not exist in the file
  EXPECT_EQ(set.particles, 700);
  // The event log's fingerprint follows what the simulator sees: the beams, not the channel or the filters.
  EXPECT_EQ(scenario_fingerprint(load_scenario(file, {{"channel.drop_probability", "0.3"}, {"particles", "700"}})),
            scenario_fingerprint(plain));
  EXPECT_NE(scenario_fingerprint(load_scenario(file, {{"robots[*].lidar.beams", "90"}})), scenario_fingerprint(plain));
  // Each bad setting is an InputError naming its key.
  for (const auto& [setting, says] : std::vector<std::pair<Setting, std::string>>{
           {{"robots[*].lidar.beamz", "90"}, "robots[0].lidar.beamz: unknown key"},
           {{"robots[*].lidar.beams", "ninety"}, "robots[0].lidar.beams: expected an integer, got 'ninety'"},
           {{"robots[7].lidar.beams", "90"}, "robots[7].lidar.beams: expected an index below 2 or *, got '7'"},
           {{"robots[x].lidar.beams", "90"}, "expected an index below 2 or *, got 'x'"},
           {{"seed.value", "1"}, "seed.value: 'seed.value' is inside something that is not a map"},
           {{"duration_s[0]", "1"}, "'duration_s' is not a list in the file"},
           {{"robots[*]..beams", "1"}, "expected a key path"},
           {{"channel.latency_s", ""}, "expected a value after '='"},
           {{"channel.latency_s", "[1, 2"}, "is not YAML"},
           {{"channel.latency_s", "-1"}, "channel.latency_s: expected"}}) {
    try {
      load_scenario(file, {setting});
      ADD_FAILURE() << setting.key << "=" << setting.value << " was accepted";
    } catch (const cmcl::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(".yaml: "), std::string::npos)
          << "a line of the file for a value it does not hold: " << e.what();
    }
  }
}

TEST(ScenarioIo, TheOriginalsBehavioursAreSwitchesOrAll) {
  const std::string file = (std::filesystem::path(CMCL_SOURCE_DIR) / "scenarios/suites/paper/env1/env1_00.yaml").string();
  const Scenario plain = load_scenario(file);
  EXPECT_EQ(plain.original, localization::OriginalBehaviours{});
  EXPECT_EQ(write_scenario(plain).find("original"), std::string::npos);  // left out when off
  const Scenario all = load_scenario(file, {{"original", "all"}});
  EXPECT_EQ(all.original, localization::OriginalBehaviours::all());
  const Scenario one = load_scenario(file, {{"original.point_fusion", "true"}});
  EXPECT_TRUE(one.original.point_fusion);
  EXPECT_FALSE(one.original.detections);
  for (const Scenario& s : {all, one}) EXPECT_EQ(load_scenario_string(write_scenario(s), file, "").original, s.original);
  // Only the detections change what the simulator senses, so only they change the event log.
  EXPECT_EQ(scenario_fingerprint(one), scenario_fingerprint(plain));
  EXPECT_NE(scenario_fingerprint(load_scenario(file, {{"original.detections", "true"}})), scenario_fingerprint(plain));
  EXPECT_NE(definition_fingerprint(one), definition_fingerprint(plain));
  for (const auto& [setting, says] :
       std::vector<std::pair<Setting, std::string>>{{{"original", "some"}, "original: expected a map of switches or 'all'"},
                                                    {{"original.stale", "true"}, "original.stale: unknown key"},
                                                    {{"original.point_fusion", "2"}, "original.point_fusion: expected"}}) {
    try {
      load_scenario(file, {setting});
      ADD_FAILURE() << setting.key << "=" << setting.value << " was accepted";
    } catch (const cmcl::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioIo, FusionRulesAndTheMessageLimitAreWrittenOnlyWhenSet) {
  const std::string file = (std::filesystem::path(CMCL_SOURCE_DIR) / "scenarios/suites/paper/env1/env1_00.yaml").string();
  const Scenario plain = load_scenario(file);
  const std::string text = write_scenario(plain);
  for (const char* key : {"fusion", "max_messages"}) EXPECT_EQ(text.find(key), std::string::npos) << key;
  const Scenario tempered =
      load_scenario(file, {{"exchange.fusion", "tempered"}, {"exchange.fusion_beta", "0.25"}, {"exchange.max_messages", "2"}});
  EXPECT_EQ(tempered.exchange.fusion, localization::FusionRule::kTempered);
  EXPECT_EQ(tempered.exchange.fusion_beta, 0.25);
  EXPECT_EQ(tempered.exchange.max_messages, 2);
  const Scenario again = load_scenario_string(write_scenario(tempered), file, "");
  EXPECT_EQ(again.exchange, tempered.exchange);
  // They change what the filters do, never what the simulator senses.
  EXPECT_EQ(scenario_fingerprint(tempered), scenario_fingerprint(plain));
  EXPECT_NE(definition_fingerprint(tempered), definition_fingerprint(plain));
  for (const char* rule : {"proposal_only", "gated"}) {
    EXPECT_NE(write_scenario(load_scenario(file, {{"exchange.fusion", rule}})).find(std::string("fusion: ") + rule), std::string::npos);
  }
}

TEST(ScenarioIo, ParticleCountFollowsThePaper) {
  Scenario s;
  const std::pair<const char*, int> cases[] = {{"env1", 10000}, {"env2", 10000}, {"env3", 2000}, {"maps/office.yaml", 10000}};
  for (const auto& [environment, count] : cases) {
    s.environment = environment;
    s.particles = 0;
    EXPECT_EQ(particle_count(s), count) << environment;
    s.particles = 321;
    EXPECT_EQ(particle_count(s), 321) << environment;
  }
}

TEST(ScenarioIo, UnwritablePathIsAWriteError) {
  TempDir dir;
  EXPECT_THROW(save_scenario(unusual_scenario(), dir.file("no/such/folder/s.yaml")), cmcl::WriteError);
}

}  // namespace
}  // namespace cmcl::scenarios
