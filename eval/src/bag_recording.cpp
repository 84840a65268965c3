#include "cmcl/eval/bag_recording.hpp"

#include "cmcl/core/input_error.hpp"

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"
#include "cmcl/localization/exchange/registry.hpp"
#include "cmcl/ros/bag.hpp"
#include "cmcl/ros/messages.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/world/map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace cmcl::eval {

std::int64_t step_time_ns(std::int64_t step, int steps_per_second) { return (step * 1000000000 + steps_per_second / 2) / steps_per_second; }

namespace {

ros::Vector3 point(const Eigen::Vector2d& p) { return {p.x(), p.y(), 0.0}; }
ros::Pose pose_msg(const Pose2& p) { return {{p.x, p.y, 0.0}, ros::yaw_quaternion(p.theta)}; }
std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  if (!in) throw InputError(path, "", "cannot be read, so the bag cannot carry it");
  return out.str();
}

/// The map files a scenario names when they are not bundled: the map, and a ROS map's image,
/// each with its path relative to the scenario's `environment` folder (docs/ros.md, "Run metadata").
std::vector<std::pair<std::string, std::string>> map_files(const scenarios::Scenario& scenario) {
  if (world::resolve_map_path(scenario.environment) != scenario.environment) return {};
  const std::filesystem::path map(scenario.map_path);
  std::vector<std::pair<std::string, std::string>> files{{map.filename().string(), read_whole(map.string())}};
  try {
    const YAML::Node yaml = YAML::LoadFile(map.string());
    if (yaml.IsMap() && yaml["image"]) {
      const std::string image = yaml["image"].as<std::string>();
      files.emplace_back(image, read_whole((map.parent_path() / image).string()));
    }
  } catch (const YAML::Exception&) {
    // A map the scenario loaded is valid YAML; a cmcl-world file has no image either way.
  }
  return files;
}

}  // namespace

struct BagRecorder::State {
  const Run& run;
  const scenarios::Scenario& scenario;
  std::filesystem::path dir;
  ros::McapWriter mcap;
  std::map<std::string, std::uint16_t> schema_ids;
  struct Channel {
    std::uint16_t id;
    std::string type, qos;
  };
  std::map<std::string, Channel> channels;
  std::vector<Pose2> truth, odom;
  std::vector<std::size_t> estimates_sent;
  std::size_t exchanges_sent = 0;
  std::vector<double> walker_s_m;
  std::int64_t time_ns = 0;

  State(const std::filesystem::path& d, const Run& r)
      : run(r),
        scenario(r.scenario()),
        dir(d),
        mcap(d / "run.mcap"),
        truth(scenario.robots.size()),
        odom(scenario.robots.size()),
        estimates_sent(scenario.robots.size(), 0),
        walker_s_m(scenario.world.walkers.size(), 0.0) {}

  void add_channel(const std::string& topic, std::string_view type, const ros::StringMap& metadata = {}) {
    auto schema = schema_ids.find(std::string(type));
    if (schema == schema_ids.end()) {
      schema = schema_ids.emplace(type, mcap.add_schema(std::string(type), "ros2msg", ros::definition(type))).first;
    }
    const auto qos = metadata.find("offered_qos_profiles");
    channels[topic] = {mcap.add_channel(schema->second, topic, "cdr", metadata), std::string(type),
                       qos == metadata.end() ? "" : qos->second};
  }
  template <class M>
  void publish(const std::string& topic, const M& message) {
    mcap.write(channels.at(topic).id, static_cast<std::uint64_t>(time_ns), ros::encode(message));
  }
  std::string robot(int r) const { return scenario.robots[static_cast<std::size_t>(r)].name; }
  ros::Header header(const std::string& frame) const { return {ros::time_from_ns(time_ns), frame}; }
  const sim::LocalizationRunner* runner() const { return run.runner(); }
};

namespace {

/// rosbag2's QoS of a latched topic (transient local, keep last 1), so that `ros2 bag play` hands
/// the map to nodes that start late.
constexpr const char* kLatchedQos =
    "- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n"
    "  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n  liveliness: 1\n  liveliness_lease_duration:\n"
    "    sec: 2147483647\n    nsec: 4294967295\n  avoid_ros_namespace_conventions: false";

ros::OccupancyGrid occupancy_grid(const world::OccupancyGrid& grid) {
  ros::OccupancyGrid m;
  m.header.frame_id = "map";
  m.resolution = static_cast<float>(grid.resolution_m);
  m.width = static_cast<std::uint32_t>(grid.width), m.height = static_cast<std::uint32_t>(grid.height);
  m.origin.position = {grid.origin_m.x(), grid.origin_m.y(), 0.0};
  m.data.reserve(grid.cells.size());
  for (const auto c : grid.cells) m.data.push_back(static_cast<std::int8_t>(c));
  return m;
}

ros::Marker marker(const ros::Header& header, const std::string& ns, int id, std::int32_t type, ros::ColorRGBA color) {
  ros::Marker m;
  m.header = header, m.ns = ns, m.id = id, m.type = type, m.color = color;
  return m;
}

}  // namespace

BagRecorder::BagRecorder(const std::filesystem::path& dir, const Run& run, const std::string& revision)
    : state_(std::make_unique<State>(dir, run)) {
  State& s = *state_;
  const auto methods = run.spec().methods;
  ros::StringMap info{{"format_version", "1"},
                      {"scenario", scenarios::write_scenario(s.scenario)},
                      {"seed", std::to_string(run.seed())},
                      {"steps_per_second", std::to_string(s.scenario.steps_per_second)},
                      {"revision", revision}};
  if (run.runner()) info["method"] = std::string(methods.front().name()), info["particles"] = std::to_string(run.particles());
  const auto files = map_files(s.scenario);
  if (!files.empty()) info["map_file"] = files.front().first;
  s.mcap.add_metadata(kBagRunMetadata, info);
  for (const auto& [name, bytes] : files) s.mcap.add_attachment(name, "application/octet-stream", 0, bytes);

  s.add_channel("/map", ros::OccupancyGrid::kType, {{"offered_qos_profiles", kLatchedQos}});
  s.add_channel("/unmapped", ros::MarkerArray::kType, {{"offered_qos_profiles", kLatchedQos}});
  s.add_channel("/tf", ros::TFMessage::kType);
  if (run.runner()) s.add_channel("/cmcl/tf", ros::TFMessage::kType);
  s.add_channel("/markers", ros::MarkerArray::kType);
  if (run.runner()) s.add_channel("/exchange", ros::BeliefMessage::kType);
  for (const auto& r : s.scenario.robots) {
    const std::string ns = "/" + r.name + "/";
    s.add_channel(ns + "ground_truth", ros::PoseStamped::kType);
    s.add_channel(ns + "odom", ros::Odometry::kType);
    s.add_channel(ns + "scan", ros::LaserScan::kType);
    if (r.camera_enabled) s.add_channel(ns + "detections", ros::RobotDetection::kType);
    if (run.runner())
      s.add_channel(ns + "pose", ros::PoseWithCovarianceStamped::kType), s.add_channel(ns + "particles", ros::PoseArray::kType);
  }
  s.publish("/map", occupancy_grid(run.world().map().grid));
  ros::MarkerArray unmapped;
  int id = 0;
  for (const auto& polygon : run.world().unmapped_objects()) {
    ros::Marker m = marker(s.header("map"), "unmapped", id++, ros::Marker::kLineStrip, {0.9f, 0.4f, 0.1f, 1.0f});
    m.scale.x = 0.03;
    for (const auto& p : polygon) m.points.push_back(point(p));
    if (!polygon.empty()) m.points.push_back(point(polygon.front()));
    unmapped.markers.push_back(std::move(m));
  }
  s.publish("/unmapped", unmapped);
}

BagRecorder::~BagRecorder() = default;

void BagRecorder::on_ground_truth(std::int64_t step, int robot, const Pose2& map_T_robot) {
  State& s = *state_;
  s.time_ns = step_time_ns(step, s.scenario.steps_per_second);
  s.truth[static_cast<std::size_t>(robot)] = map_T_robot;
  s.publish("/" + s.robot(robot) + "/ground_truth", ros::PoseStamped{s.header("map"), pose_msg(map_T_robot)});
}

void BagRecorder::on_odometry(std::int64_t, int robot, const Pose2& odom_T_robot) {
  State& s = *state_;
  s.odom[static_cast<std::size_t>(robot)] = odom_T_robot;
  ros::Odometry m;
  m.header = s.header(s.robot(robot) + "/odom");
  m.child_frame_id = s.robot(robot) + "/base_link";
  m.pose = pose_msg(odom_T_robot);
  s.publish("/" + s.robot(robot) + "/odom", m);
}

void BagRecorder::on_scan(std::int64_t, int robot, const robots::Scan& scan) {
  State& s = *state_;
  const auto& lidar = s.scenario.robots[static_cast<std::size_t>(robot)].lidar;
  ros::LaserScan m;
  m.header = s.header(s.robot(robot) + "/base_link");
  const auto n = scan.ranges_m.size();
  m.angle_min = static_cast<float>(scan.angle_min_rad);
  m.angle_increment = static_cast<float>(scan.angle_increment_rad);
  m.angle_max = static_cast<float>(scan.angle_min_rad + static_cast<double>(n ? n - 1 : 0) * scan.angle_increment_rad);
  m.scan_time = static_cast<float>(1.0 / lidar.rate_hz);
  m.range_min = 0.0f, m.range_max = static_cast<float>(scan.range_max_m);
  m.ranges.resize(n);
  // REP 117: a beam with no return reads +inf.
  for (std::size_t i = 0; i < n; ++i) m.ranges[i] = scan.hit[i] ? scan.ranges_m[i] : std::numeric_limits<float>::infinity();
  s.publish("/" + s.robot(robot) + "/scan", m);
}

void BagRecorder::on_detection(std::int64_t, const sim::Detection& d) {
  State& s = *state_;
  ros::RobotDetection m;
  m.header = s.header(s.robot(d.observer) + "/base_link");
  m.observer = s.robot(d.observer), m.target = s.robot(d.target);
  m.range = d.measurement.range_m, m.bearing = d.measurement.bearing_rad;
  m.position = {m.range * std::cos(m.bearing), m.range * std::sin(m.bearing), 0.0};
  s.publish("/" + m.observer + "/detections", m);
}

void BagRecorder::on_step_end(std::int64_t step) {
  State& s = *state_;
  const int sps = s.scenario.steps_per_second;
  const auto* runner = s.runner();
  // What a robot records (odom -> base_link) on /tf; the filters' map -> odom on /cmcl/tf, so a
  // localizer run on the bag (AMCL, Beluga) publishes its own map -> odom beside it.
  ros::TFMessage tf, estimated;
  for (std::size_t i = 0; i < s.scenario.robots.size(); ++i) {
    const int r = static_cast<int>(i);
    const std::string name = s.robot(r);
    tf.transforms.push_back(
        {s.header(name + "/odom"), name + "/base_link", point(s.odom[i].translation()), ros::yaw_quaternion(s.odom[i].theta)});
    if (!runner || runner->estimates(r).size() == s.estimates_sent[i]) continue;
    const sim::TimedPose& estimate = runner->estimates(r).back();
    s.estimates_sent[i] = runner->estimates(r).size();
    const Pose2 map_T_odom = estimate.pose * s.odom[i].inverse();
    estimated.transforms.push_back(
        {s.header("map"), name + "/odom", point(map_T_odom.translation()), ros::yaw_quaternion(map_T_odom.theta)});
    const localization::PoseEstimate spread = runner->filter(r).estimate();
    ros::PoseWithCovarianceStamped pose{s.header("map"), pose_msg(estimate.pose), {}};
    pose.covariance[0] = spread.covariance_xy(0, 0), pose.covariance[1] = spread.covariance_xy(0, 1);
    pose.covariance[6] = spread.covariance_xy(1, 0), pose.covariance[7] = spread.covariance_xy(1, 1);
    // The heading's variance as a wrapped normal's: -2 ln(1 - circular variance).
    pose.covariance[35] = -2.0 * std::log(std::max(1e-300, 1.0 - spread.circular_variance));
    s.publish("/" + name + "/pose", pose);
  }
  s.publish("/tf", tf);
  if (!estimated.transforms.empty()) s.publish("/cmcl/tf", estimated);
  if (runner && step % (sps / kBagParticlesRateHz) == 0) {
    for (std::size_t i = 0; i < s.scenario.robots.size(); ++i) {
      const auto& particles = runner->filter(static_cast<int>(i)).particles();
      const std::size_t n = std::min(kBagParticles, particles.size());
      ros::PoseArray m{s.header("map"), {}};
      for (std::size_t k = 0; k < n; ++k) m.poses.push_back(pose_msg(particles.pose(k * particles.size() / n)));
      s.publish("/" + s.robot(static_cast<int>(i)) + "/particles", m);
    }
  }
  if (runner) {
    const auto& exchanges = runner->exchanges();
    const auto method = s.run.spec().methods.front();
    for (; s.exchanges_sent < exchanges.size(); ++s.exchanges_sent) {
      const sim::ExchangeRecord& e = exchanges[s.exchanges_sent];
      ros::BeliefMessage m;
      m.header = s.header("map");  // sent at this step
      m.method = std::string(method.name()), m.sender = s.robot(e.sender), m.receiver = s.robot(e.receiver);
      m.reply = e.message.reply, m.fate = sim::fate_name(e.fate);
      if (e.delivered_s) m.delivered = ros::time_from_ns(static_cast<std::int64_t>(std::llround(*e.delivered_s * 1e9)));
      m.data = localization::encode_message(e.message);
      const localization::MessageGeometry g = localization::message_geometry(e.message);
      std::vector<Eigen::Vector2d> at = g.points;
      std::vector<double> weights = g.weights;
      if (at.empty()) {
        for (const auto& c : g.gaussians) at.push_back(c.mean_m);
        for (const auto& b : g.boxes) at.push_back((b.min_m + b.max_m) / 2.0), weights.push_back(b.density * (b.max_m - b.min_m).prod());
      }
      // One weight per point; equal ones where the message has none.
      if (weights.size() != at.size()) weights.assign(at.size(), 1.0 / static_cast<double>(std::max<std::size_t>(1, at.size())));
      for (const auto& p : at) m.points.push_back(point(p));
      m.weights = std::move(weights);
      s.publish("/exchange", m);
    }
  }
  if (step % (sps / scenarios::kSampleRateHz) == 0) {
    ros::MarkerArray markers;
    const ros::Header map = s.header("map");
    markers.markers.push_back(marker(map, "", 0, ros::Marker::kCube, {}));
    markers.markers.back().action = ros::Marker::kDeleteAll;
    for (std::size_t i = 0; i < s.scenario.robots.size(); ++i) {
      const auto& body = s.scenario.robots[i].body;
      ros::Marker m = marker(map, "robots", static_cast<int>(i), ros::Marker::kCube, {0.2f, 0.4f, 0.9f, 0.9f});
      m.pose = pose_msg(s.truth[i]), m.scale = {body.length_m, body.width_m, 0.2};
      markers.markers.push_back(std::move(m));
    }
    for (std::size_t w = 0; w < s.walker_s_m.size(); ++w) {
      const double radius = s.scenario.world.walkers[w].radius_m;
      ros::Marker m = marker(map, "walkers", static_cast<int>(w), ros::Marker::kCylinder, {0.9f, 0.2f, 0.6f, 0.9f});
      m.pose.position = point(s.run.world().walker_routes()[w].at(s.walker_s_m[w]));
      m.scale = {2 * radius, 2 * radius, 1.7};
      markers.markers.push_back(std::move(m));
    }
    if (runner) {
      const double now = sim::step_time_s(step, sps);
      int id = 0;
      for (const auto& e : runner->exchanges()) {
        if (!e.delivered_s || e.sent_s > now || *e.delivered_s < now) continue;
        ros::Marker m = marker(map, "messages", id++, ros::Marker::kArrow, {0.1f, 0.7f, 0.3f, 1.0f});
        m.scale = {0.05, 0.12, 0.15};
        m.points = {point(s.truth[static_cast<std::size_t>(e.sender)].translation()),
                    point(s.truth[static_cast<std::size_t>(e.receiver)].translation())};
        markers.markers.push_back(std::move(m));
      }
    }
    s.publish("/markers", markers);
  }
  // The walkers move as in the simulator, from the robots' true positions of this step.
  std::vector<Eigen::Vector2d> robots_m;
  for (const auto& p : s.truth) robots_m.push_back(p.translation());
  s.run.world().advance_walkers(s.walker_s_m, robots_m);
}

void BagRecorder::close() {
  State& s = *state_;
  s.mcap.close();
  std::vector<ros::TopicInfo> topics;
  for (const auto& [topic, channel] : s.channels)
    topics.push_back({topic, channel.type, s.mcap.channel_counts().at(channel.id), channel.qos});
  const auto start = static_cast<std::int64_t>(s.mcap.start_ns().value_or(0));
  write_file(s.dir / "metadata.yaml", ros::rosbag2_metadata("run.mcap", topics, start, static_cast<std::int64_t>(s.mcap.end_ns())),
             Durability::kAtomic);
}

}  // namespace cmcl::eval
