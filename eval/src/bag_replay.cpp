#include "cmcl/eval/bag_replay.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/eval/bag_recording.hpp"
#include "cmcl/ros/messages.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

namespace cmcl::eval {
namespace {

/// A message's stamp more than this after the one before it on its topic is a clock jump.
constexpr std::int64_t kMaxGapNs = std::int64_t{600} * 1000000000;

const ros::StringMap* run_metadata(const ros::Bag& bag) {
  for (const auto& [name, values] : bag.metadata) {
    if (name == kBagRunMetadata) return &values;
  }
  return nullptr;
}

std::string get(const ros::StringMap& m, const std::string& key, const std::string& where) {
  const auto it = m.find(key);
  if (it == m.end()) throw InputError(where, key, "missing from the bag's run metadata");
  return it->second;
}

/// A temporary folder removed with it.
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    std::random_device seed;
    path = std::filesystem::temp_directory_path() / ("cmcl-bag-" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(path);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

/// A cmcl bag: its scenario read from the run metadata, its map from the bag's attachments when
/// it is not a bundled one, written into `map_folder` (a temporary one when none), at the place the
/// scenario's relative `environment` names (under its file name when it is absolute).
BagInput cmcl_bag(const ros::Bag& bag, const ros::StringMap& info, const std::optional<std::filesystem::path>& map_folder) {
  const std::string where = bag.path + ": metadata " + kBagRunMetadata;
  BagInput in;
  std::string text = get(info, "scenario", where);
  const auto map_file = info.find("map_file");
  std::optional<TemporaryFolder> temporary;
  if (!map_folder) temporary.emplace();
  std::filesystem::path base = map_folder ? *map_folder : temporary->path;
  if (map_file != info.end()) {
    YAML::Node yaml;
    try {
      yaml = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw InputError(where, "scenario", e.msg);
    }
    if (!yaml.IsMap() || !yaml["environment"] || !yaml["environment"].IsScalar()) throw InputError(where, "scenario", "no environment");
    std::filesystem::path environment(yaml["environment"].Scalar());
    if (environment.is_absolute()) {
      environment = environment.filename();
      yaml["environment"] = environment.string();
      text = YAML::Dump(yaml);
    }
    // The map goes where `environment`, taken from `base`, points: as deep as its "..".
    for (const auto& part : environment) {
      if (part == "..") base /= "d";
    }
    const std::filesystem::path map_at = (base / environment).lexically_normal();
    for (const auto& a : bag.attachments) {
      const std::filesystem::path name(a.name);
      if (name.empty() || name.is_absolute() || std::any_of(name.begin(), name.end(), [](const auto& p) { return p == ".."; })) {
        throw InputError(where, "attachment", "'" + a.name + "': expected a file name inside the map's folder");
      }
      const auto target = a.name == map_file->second ? map_at : map_at.parent_path() / name;
      std::filesystem::create_directories(target.parent_path());
      write_file(target, a.data, Durability::kAtomic);
    }
  }
  in.scenario = scenarios::load_scenario_string(text, where + " scenario", base.string());
  in.map = std::make_shared<const world::Map>(world::load_map(in.scenario.map_path));
  const auto number = [&](const std::string& key) {
    const std::string value = get(info, key, where);
    std::size_t used = 0;
    std::uint64_t v = 0;
    try {
      v = std::stoull(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty() || value[0] == '-') throw InputError(where, key, "'" + value + "', expected a count");
    return v;
  };
  in.seed = number("seed");
  if (info.count("method")) {
    const auto method = localization::MethodId::parse(info.at("method"));
    if (!method) throw InputError(where, "method", "unknown method '" + info.at("method") + "'");
    in.method = *method;
    in.particles = static_cast<int>(number("particles"));
  }
  return in;
}

std::vector<RobotTopics> cmcl_topics(const scenarios::Scenario& scenario) {
  std::vector<RobotTopics> out;
  for (const auto& r : scenario.robots) {
    const std::string ns = "/" + r.name + "/";
    RobotTopics t{r.name, ns + "scan", ns + "odom", ns + "ground_truth", {}};
    if (r.camera_enabled) t.detections.push_back({ns + "detections", ""});
    out.push_back(std::move(t));
  }
  return out;
}

/// The decoded messages of one topic with its role.
enum class Role { kScan, kOdometry, kTruth, kDetection };
struct TopicRole {
  Role role;
  int robot = 0;
  int target = -1;   ///< for detections without names in them
  std::string type;  ///< set from the bag
};

/// The robot named `name` in the topic map, or -1.
int robot_index(const std::vector<RobotTopics>& topics, const std::string& name) {
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i].robot == name) return static_cast<int>(i);
  }
  return -1;
}

std::map<std::string, TopicRole> topic_roles(const ros::Bag& bag, const std::vector<RobotTopics>& topics, const std::string& source) {
  std::map<std::string, TopicRole> roles;
  const auto add = [&](const std::string& key, const std::string& topic, TopicRole role, std::vector<std::string_view> types) {
    const auto it = bag.topic_types.find(topic);
    if (it == bag.topic_types.end()) {
      std::string known;
      for (const auto& [name, type] : bag.topic_types) known += (known.empty() ? "" : ", ") + name;
      throw InputError(source, key, "no topic " + topic + " in " + bag.path + " (it has " + known + ")");
    }
    if (std::find(types.begin(), types.end(), it->second) == types.end()) {
      std::string expected;
      for (const auto t : types) expected += (expected.empty() ? "" : " or ") + std::string(t);
      throw InputError(source, key, "topic " + topic + " has messages of type '" + it->second + "', expected " + expected);
    }
    role.type = it->second;
    if (!roles.emplace(topic, role).second) throw InputError(source, key, "topic " + topic + " is given twice");
  };
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const auto& t = topics[i];
    const int r = static_cast<int>(i);
    const std::string key = "robots[" + std::to_string(i) + "].";
    add(key + "scan", t.scan, {Role::kScan, r, -1, ""}, {ros::LaserScan::kType});
    add(key + "odom", t.odom, {Role::kOdometry, r, -1, ""}, {ros::Odometry::kType, ros::PoseStamped::kType});
    if (!t.ground_truth.empty()) {
      add(key + "ground_truth", t.ground_truth, {Role::kTruth, r, -1, ""}, {ros::PoseStamped::kType, ros::Odometry::kType});
    }
    for (const auto& d : t.detections) {
      TopicRole role{Role::kDetection, r, -1, ""};
      if (!d.target.empty()) {
        role.target = robot_index(topics, d.target);
        if (role.target < 0 || role.target == r)
          throw InputError(source, key + "detections", "target '" + d.target + "' is not another robot of the map");
      }
      add(key + "detections", d.topic, role,
          {ros::RobotDetection::kType, ros::IndexedRobotDetection::kType, ros::PoseStamped::kType, ros::PointStamped::kType});
      if (role.target < 0 && (roles.at(d.topic).type == ros::PoseStamped::kType || roles.at(d.topic).type == ros::PointStamped::kType)) {
        throw InputError(source, key + "detections", "topic " + d.topic + " carries no robot names: give its target");
      }
    }
  }
  return roles;
}

/// One step's events, before they are put in the simulator's order.
struct StepEvents {
  std::vector<std::optional<Pose2>> truth, odometry;
  std::vector<std::vector<robots::Scan>> scans;
  std::vector<sim::Detection> detections;
};

Pose2 pose2(const ros::Pose& p) { return {p.position.x, p.position.y, wrap_angle(ros::quaternion_yaw(p.orientation))}; }

/// The header and pose of an Odometry or a PoseStamped message (odometry and ground truth topics).
std::pair<ros::Header, Pose2> stamped_pose(const std::string& type, std::string_view data) {
  if (type == ros::Odometry::kType) {
    const auto msg = ros::decode<ros::Odometry>(data);
    return {msg.header, pose2(msg.pose)};
  }
  const auto msg = ros::decode<ros::PoseStamped>(data);
  return {msg.header, pose2(msg.pose)};
}

/// A float of a scan as the scenario's double when it is that double rounded (a cmcl bag's), so
/// that the filters see the simulator's values to the bit; the float itself otherwise.
double exact(float value, double configured) { return static_cast<float>(configured) == value ? configured : value; }

robots::Scan to_scan(const ros::LaserScan& m, const robots::LidarConfig& lidar) {
  const robots::Scan configured = robots::empty_scan(lidar);
  robots::Scan scan;
  scan.angle_min_rad = exact(m.angle_min, configured.angle_min_rad);
  scan.angle_increment_rad = exact(m.angle_increment, configured.angle_increment_rad);
  scan.range_max_m = exact(m.range_max, lidar.range_max_m);
  scan.ranges_m.resize(m.ranges.size());
  scan.hit.resize(m.ranges.size());
  for (std::size_t i = 0; i < m.ranges.size(); ++i) {
    const float r = m.ranges[i];
    const bool hit = std::isfinite(r) && r >= m.range_min && r <= m.range_max;
    scan.ranges_m[i] = hit ? r : static_cast<float>(scan.range_max_m);
    scan.hit[i] = hit;
  }
  return scan;
}

std::shared_ptr<sim::EventRecording> to_events(const ros::Bag& bag, const scenarios::Scenario& scenario,
                                               const std::vector<RobotTopics>& topics, const std::string& source, std::int64_t t0_ns) {
  const auto roles = topic_roles(bag, topics, source);
  const std::size_t n = topics.size();
  const int sps = scenario.steps_per_second;
  std::map<std::int64_t, StepEvents> steps;
  std::map<std::string, std::int64_t> last_stamp;
  for (const auto& m : bag.messages) {
    const auto role = roles.find(m.topic);
    if (role == roles.end()) continue;
    const TopicRole& r = role->second;
    const auto fail = [&](const std::string& problem) { throw InputError(m.where, m.topic, problem); };
    try {
      ros::Header header;
      std::optional<Pose2> pose;
      std::optional<robots::Scan> scan;
      std::optional<sim::Detection> detection;
      const auto& type = r.type;
      if (type == ros::LaserScan::kType) {
        const auto msg = ros::decode<ros::LaserScan>(m.data);
        header = msg.header;
        scan = to_scan(msg, scenario.robots[static_cast<std::size_t>(r.robot)].lidar);
        const auto beams = static_cast<std::size_t>(scenario.robots[static_cast<std::size_t>(r.robot)].lidar.beams);
        if (scan->ranges_m.size() != beams)
          fail("a scan of " + std::to_string(scan->ranges_m.size()) + " beams, expected " + std::to_string(beams));
      } else if (r.role == Role::kOdometry || r.role == Role::kTruth) {
        std::tie(header, pose) = stamped_pose(type, m.data);
      } else {
        sim::Detection d;
        d.observer = r.robot, d.target = r.target;
        Eigen::Vector2d at;
        if (type == ros::RobotDetection::kType) {
          const auto msg = ros::decode<ros::RobotDetection>(m.data);
          header = msg.header;
          d.target = robot_index(topics, msg.target);
          if (d.target < 0 || d.target == d.observer) fail("a detection of '" + msg.target + "', not another robot of the run");
          d.measurement = {msg.range, msg.bearing};
        } else {
          if (type == ros::IndexedRobotDetection::kType) {
            const auto msg = ros::decode<ros::IndexedRobotDetection>(m.data);
            header = msg.header, at = {msg.pose.position.x, msg.pose.position.y};
            if (msg.detected_id < 0 || msg.detected_id >= static_cast<int>(n) || msg.detected_id == d.observer) {
              fail("detected_id " + std::to_string(msg.detected_id) + " is not another robot's index in the topic map");
            }
            d.target = msg.detected_id;
          } else if (type == ros::PoseStamped::kType) {
            const auto msg = ros::decode<ros::PoseStamped>(m.data);
            header = msg.header, at = {msg.pose.position.x, msg.pose.position.y};
          } else {
            const auto msg = ros::decode<ros::PointStamped>(m.data);
            header = msg.header, at = {msg.point.x, msg.point.y};
          }
          d.measurement = {at.norm(), std::atan2(at.y(), at.x())};
        }
        if (!(d.measurement.range_m >= 1e-3 && d.measurement.range_m <= 1e4) || !std::isfinite(d.measurement.bearing_rad)) {
          fail("a detection at range " + std::to_string(d.measurement.range_m) + " m, expected 1 mm to 10 km");
        }
        detection = d;
      }
      if (pose && !(std::isfinite(pose->x) && std::isfinite(pose->y) && std::isfinite(pose->theta))) fail("a pose that is not finite");
      const std::int64_t stamp = ros::to_ns(header.stamp);
      const auto previous = last_stamp.find(m.topic);
      if (previous != last_stamp.end() && stamp < previous->second) {
        fail("clock jump: stamp " + std::to_string(stamp) + " ns after " + std::to_string(previous->second) + " ns on the same topic");
      }
      if (previous != last_stamp.end() && stamp - previous->second > kMaxGapNs) {
        fail("clock jump: stamp " + std::to_string(stamp) + " ns, more than 600 s after the one before it");
      }
      last_stamp[m.topic] = stamp;
      if (stamp < t0_ns) fail("stamp " + std::to_string(stamp) + " ns before the recording's start " + std::to_string(t0_ns) + " ns");
      const auto step = static_cast<std::int64_t>(std::llround(static_cast<long double>(stamp - t0_ns) * sps / 1e9L));
      auto [it, inserted] = steps.try_emplace(step);
      if (inserted) it->second.truth.resize(n), it->second.odometry.resize(n), it->second.scans.resize(n);
      StepEvents& e = it->second;
      const auto i = static_cast<std::size_t>(r.robot);
      if (r.role == Role::kTruth) e.truth[i] = pose;
      if (r.role == Role::kOdometry) e.odometry[i] = pose;
      if (scan) e.scans[i].push_back(std::move(*scan));
      if (detection) e.detections.push_back(*detection);
    } catch (const ros::CdrError& error) {
      fail(std::string("not a ") + r.type + ": " + error.what());
    } catch (const std::bad_alloc&) {
      fail(std::string("not a ") + r.type + ": a size beyond memory");
    }
  }
  if (steps.empty()) throw InputError(bag.path, "", "no message on the topics the run needs");
  if (steps.rbegin()->first > std::int64_t{36000} * sps)
    throw InputError(bag.path, "", "longer than 10 hours, the longest run cmcl replays");
  auto events = std::make_shared<sim::EventRecording>();
  for (std::int64_t step = 0; step <= steps.rbegin()->first; ++step) {
    const auto it = steps.find(step);
    if (it != steps.end()) {
      const StepEvents& e = it->second;
      for (std::size_t i = 0; i < n; ++i) {
        const int robot = static_cast<int>(i);
        if (e.truth[i]) events->on_ground_truth(step, robot, *e.truth[i]);
        if (e.odometry[i]) events->on_odometry(step, robot, *e.odometry[i]);
        for (const auto& scan : e.scans[i]) events->on_scan(step, robot, scan);
      }
      for (const auto& d : e.detections) events->on_detection(step, d);
    }
    events->on_step_end(step);
  }
  return events;
}

/// The header stamp of a message whose type begins with a std_msgs/Header (every type read here).
std::int64_t stamp_ns(const ros::BagMessage& m) {
  try {
    ros::CdrReader in(m.data);
    ros::Time t;
    t.sec = in.get<std::int32_t>(), t.nanosec = in.get<std::uint32_t>();
    return ros::to_ns(t);
  } catch (const ros::CdrError& e) {
    throw InputError(m.where, m.topic, std::string("no header: ") + e.what());
  }
}

/// The centre of the first cell of the map, from its bottom row, with free space 0.5 m around it
/// (more than a robot's clearance): a start the scenario accepts for a filter that ignores it.
Pose2 first_free_pose(const world::Map& map) {
  const auto& g = map.grid;
  const int k = static_cast<int>(std::ceil(0.5 / g.resolution_m));
  const auto free = [&](int x, int y) { return g.contains({x, y}) && g.at({x, y}) == world::Cell::kFree; };
  for (int y = k; y + k < g.height; ++y) {
    for (int x = k; x + k < g.width; ++x) {
      bool clear = true;
      for (int dy = -k; dy <= k && clear; ++dy) {
        for (int dx = -k; dx <= k && clear; ++dx) clear = free(x + dx, y + dy);
      }
      if (clear) return {g.origin_m.x() + (x + 0.5) * g.resolution_m, g.origin_m.y() + (y + 0.5) * g.resolution_m, 0.0};
    }
  }
  throw InputError(map.path, "", "no free space 0.5 m wide: the filters need some");
}

/// A scenario name (letters, digits, '_', '-') from a bag's file or folder name.
std::string scenario_name(const std::string& bag_path) {
  std::string name = std::filesystem::path(bag_path).lexically_normal().stem().string();
  if (name.empty()) name = std::filesystem::path(bag_path).lexically_normal().parent_path().filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  }
  return name.empty() ? "recording" : name;
}

/// A YAML double-quoted string.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// The topic map of TOPICS.yaml (docs/ros.md, "The topic map"), its step rate and each robot's filter start.
struct TopicMap {
  int steps_per_second = 60;
  std::vector<RobotTopics> robots;
  std::vector<std::string> filters;
  std::vector<std::optional<Pose2>> starts;  ///< where a robot without ground truth starts
};

TopicMap read_topic_map(const std::string& topics_yaml) {
  // The project's strict reader: its limits, no repeated keys, no unknown ones (a misspelt key
  // would otherwise be dropped, and with it a robot's ground truth).
  const world::YamlNode root = world::YamlNode::load_file(topics_yaml);
  root.expect_unique_keys();
  root.expect_keys({"steps_per_second", "robots"});
  const auto text = [&](const world::YamlNode& parent, const std::string& child) {
    const auto node = parent.find(child);
    const std::string key = parent.key() + "." + child;
    if (!node) throw InputError(topics_yaml, parent.line(), key, "missing, expected a topic name");
    if (!node->is_scalar()) node->fail("missing, expected a topic name");
    return node->raw().Scalar();
  };
  TopicMap map;
  if (const auto sps = root.find("steps_per_second")) {
    int value = 0;
    if (!sps->is_scalar() || !YAML::convert<int>::decode(sps->raw(), value) || value < 10 || value > 1000 ||
        value % scenarios::kSampleRateHz != 0) {
      sps->fail("'" + (sps->is_scalar() ? sps->raw().Scalar() : std::string("...")) + "', expected a multiple of 10 in [10, 1000]");
    }
    map.steps_per_second = value;
  }
  const auto robots = root.find("robots");
  if (!robots || !robots->is_sequence() || robots->raw().size() < 1) {
    throw InputError(topics_yaml, robots ? robots->line() : 0, "robots", "missing, expected a list of robots");
  }
  for (const world::YamlNode& r : robots->elements()) {
    if (!r.is_map()) r.fail("expected a map of the robot's name and topics");
    r.expect_keys({"name", "scan", "odom", "ground_truth", "filter", "start", "detections"});
    RobotTopics t;
    t.robot = text(r, "name");
    t.scan = text(r, "scan");
    t.odom = text(r, "odom");
    if (r.has("ground_truth")) t.ground_truth = text(r, "ground_truth");
    std::optional<Pose2> start;
    if (const auto at = r.find("start")) {
      std::vector<double> v;
      if (!at->is_sequence() || at->raw().size() != 3 || !YAML::convert<std::vector<double>>::decode(at->raw(), v) ||
          !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
        at->fail("expected [x, y, theta], m and rad");
      }
      start = Pose2{v[0], v[1], wrap_angle(v[2])};
    }
    if (const auto detections = r.find("detections")) {
      if (!detections->is_sequence()) detections->fail("expected a list of {topic, target}");
      for (const world::YamlNode& d : detections->elements()) {
        if (!d.is_map()) d.fail("expected {topic: TOPIC} or {topic: TOPIC, target: ROBOT}");
        d.expect_keys({"topic", "target"});
        t.detections.push_back({text(d, "topic"), d.has("target") ? text(d, "target") : ""});
      }
    }
    const std::string filter = r.has("filter") ? text(r, "filter") : "global";
    if (filter != "global" && filter != "tracking") r["filter"].fail("'" + filter + "', expected global or tracking");
    for (const auto& other : map.robots) {
      if (other.robot == t.robot) r["name"].fail("robot '" + t.robot + "' is named twice");
    }
    map.filters.push_back(filter);
    map.starts.push_back(start);
    map.robots.push_back(std::move(t));
  }
  return map;
}

/// A scenario for a recording of other robots: the recording starts at the earliest header stamp
/// of the topics used (`t0_ns`); each robot starts where its ground truth first puts it (or as the
/// topic map says), and its LiDAR is what its first scan says.
BagInput recorded_bag(const ros::Bag& bag, const std::string& topics_yaml, const TopicMap& map, const std::string& map_path,
                      std::int64_t& t0_ns) {
  const auto& topics = map.robots;
  const auto& filters = map.filters;
  const int sps = map.steps_per_second;
  std::map<std::string, std::size_t> first;
  for (std::size_t k = 0; k < bag.messages.size(); ++k) first.try_emplace(bag.messages[k].topic, k);
  const auto loaded = std::make_shared<const world::Map>(world::load_map(map_path));
  t0_ns = INT64_MAX;
  std::int64_t end_ns = 0;
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "format: cmcl-scenario\nversion: 1\nname: " << scenario_name(bag.path)
       << "\nenvironment: " << quoted(std::filesystem::absolute(map_path).string()) << "\nseed: 1\nsteps_per_second: " << sps
       << "\nrobots:\n";
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const auto& t = topics[i];
    const std::string key = "robots[" + std::to_string(i) + "]";
    for (const auto& topic : {t.scan, t.odom, t.ground_truth}) {
      if (!topic.empty() && !first.count(topic)) throw InputError(topics_yaml, key, "no message on " + topic + " in " + bag.path);
      if (!topic.empty()) t0_ns = std::min(t0_ns, stamp_ns(bag.messages[first.at(topic)]));
    }
    const auto& scan_msg = bag.messages[first.at(t.scan)];
    ros::LaserScan scan;
    try {
      scan = ros::decode<ros::LaserScan>(scan_msg.data);
    } catch (const ros::CdrError& e) {
      throw InputError(scan_msg.where, t.scan, std::string("not a ") + std::string(ros::LaserScan::kType) + ": " + e.what());
    }
    // The start: the first ground truth, else the topic map's, else (a global filter ignores it)
    // the first free cell of the map.
    Pose2 start;
    if (!t.ground_truth.empty()) {
      const auto& truth = bag.messages[first.at(t.ground_truth)];
      const std::string& truth_type = bag.topic_types.at(t.ground_truth);
      try {
        start = stamped_pose(truth_type, truth.data).second;
      } catch (const ros::CdrError& e) {
        throw InputError(truth.where, t.ground_truth, "not a " + truth_type + ": " + e.what());
      }
    } else if (map.starts[i]) {
      start = *map.starts[i];
    } else if (filters[i] == "tracking") {
      throw InputError(topics_yaml, key + ".filter", "tracking needs the robot's ground_truth or its start");
    } else {
      start = first_free_pose(*loaded);
    }
    const auto beams = scan.ranges.size();
    const double fov = static_cast<double>(beams) * std::abs(scan.angle_increment);
    const bool full = fov >= 2 * std::numbers::pi - 1e-3;
    yaml << "  - name: " << t.robot << "\n    start: [" << start.x << ", " << start.y << ", " << start.theta << "]\n    goals: [["
         << start.x << ", " << start.y << "]]\n    filter: " << filters[i] << "\n    lidar: {beams: " << beams
         << ", fov_deg: " << (full ? 360.0 : (static_cast<double>(beams) - 1) * std::abs(scan.angle_increment) * 180 / std::numbers::pi)
         << ", range_max_m: " << scan.range_max << ", rate_hz: " << sps
         << "}\n    camera: {enabled: " << (t.detections.empty() ? "false" : "true") << "}\n";
  }
  for (const auto& m : bag.messages) end_ns = std::max(end_ns, m.time_ns);
  std::int64_t first_ns = INT64_MAX;
  for (const auto& m : bag.messages) first_ns = std::min(first_ns, m.time_ns);
  yaml << "duration_s: " << std::max(1.0, static_cast<double>(end_ns - first_ns) * 1e-9 + 1.0) << "\n";
  BagInput in;
  in.scenario = scenarios::load_scenario_string(yaml.str(), topics_yaml + " (the scenario made for " + bag.path + ")", "");
  in.map = loaded;
  return in;
}

}  // namespace

BagInput read_bag_input(const std::string& bag_path, const std::optional<std::string>& topics_yaml,
                        const std::optional<std::string>& map_path, const std::optional<std::filesystem::path>& map_folder) {
  const ros::Bag bag = ros::read_bag(bag_path);
  std::vector<RobotTopics> topics;
  std::int64_t t0_ns = 0;
  BagInput in;
  std::string source = bag_path;
  if (topics_yaml) {
    if (!map_path) throw InputError(*topics_yaml, "", "a topic map needs --map MAP.yaml, the map the filters use");
    const TopicMap map = read_topic_map(*topics_yaml);
    topic_roles(bag, map.robots, *topics_yaml);  // every topic there, of a known type, before anything is read
    in = recorded_bag(bag, *topics_yaml, map, *map_path, t0_ns);
    topics = map.robots;
    source = *topics_yaml;
  } else {
    const ros::StringMap* info = run_metadata(bag);
    if (!info) throw InputError(bag_path, "", "not a bag that cmcl wrote (no run metadata): give --topics TOPICS.yaml and --map MAP.yaml");
    in = cmcl_bag(bag, *info, map_folder);
    topics = cmcl_topics(in.scenario);
  }
  in.events = to_events(bag, in.scenario, topics, source, t0_ns);
  return in;
}

}  // namespace cmcl::eval
