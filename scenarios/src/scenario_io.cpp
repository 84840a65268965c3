#include "cmcl/scenarios/scenario_io.hpp"

#include "cmcl/world/distance_field.hpp"
#include "cmcl/input_error.hpp"
#include "cmcl/world/planner.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

namespace cmcl::scenarios {
namespace {

using cmcl::InputError;
using world::YamlNode;

constexpr int kMaxStepsPerSecond = 10000;
constexpr int kMaxRateHz = 10000;
constexpr int kMaxBeams = 100000;
constexpr int kMaxParticles = 10000000;
constexpr double kFullCircleDeg = 360.0;
constexpr double kFullCircleRad = 2.0 * std::numbers::pi;

constexpr std::array<std::pair<const char*, FilterInit>, 3> kFilterNames{{
    {"global", FilterInit::kGlobal},
    {"tracking", FilterInit::kTracking},
    {"delocalized", FilterInit::kDelocalized},
}};

/// Shortest text that reads back to exactly `v` (std::to_chars without a format).
std::string number_text(double v) {
  std::array<char, 64> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), result.ptr);
}

std::string point_text(const Eigen::Vector2d& p) { return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ")"; }

// ---------------------------------------------------------------------------------------------
// Reading

enum class Bound { kPositive, kNonNegative };

double bounded(const YamlNode& node, Bound bound) {
  const double v = node.as_double();
  if (bound == Bound::kPositive && !(v > 0.0)) node.fail("expected a number > 0, got " + node.as_string());
  if (bound == Bound::kNonNegative && !(v >= 0.0)) node.fail("expected a number >= 0, got " + node.as_string());
  return v;
}

/// The optional `key` of `block` into `value`, which keeps its default when the key is absent.
void read(const YamlNode& block, const char* key, Bound bound, double& value) {
  if (const auto node = block.find(key)) value = bounded(*node, bound);
}

void read_rate(const YamlNode& block, const char* key, int& rate_hz) {
  if (const auto node = block.find(key)) rate_hz = static_cast<int>(node->as_int(1, kMaxRateHz));
}

/// Three numbers, each checked against `bound`.
std::array<double, 3> read_triple(const YamlNode& node, Bound bound) {
  node.as_numbers(3);
  const auto items = node.elements();
  return {bounded(items[0], bound), bounded(items[1], bound), bounded(items[2], bound)};
}

/// A field of view given as `fov_deg` (the documented key) or `fov_rad` (what the writer uses
/// when no double in degrees converts to the value exactly), in (0, 360] degrees.
void read_fov(const YamlNode& block, double& fov_rad) {
  const auto deg = block.find("fov_deg");
  const auto rad = block.find("fov_rad");
  if (deg && rad) rad->fail("give fov_deg or fov_rad, not both");
  if (deg) {
    const double d = deg->as_double();
    if (!(d > 0.0 && d <= kFullCircleDeg)) deg->fail("expected a field of view in (0, 360] degrees, got " + deg->as_string());
    fov_rad = degrees_to_radians(d);
  } else if (rad) {
    const double r = rad->as_double();
    if (!(r > 0.0 && r <= kFullCircleRad)) rad->fail("expected a field of view in (0, 2 pi] rad, got " + rad->as_string());
    fov_rad = r;
  }
}

std::optional<YamlNode> find_in(const YamlNode& robot, const char* block, const char* key) {
  const auto b = robot.find(block);
  return b ? b->find(key) : std::nullopt;
}

/// Fails at `block.key` of the robot when the file gives it, else at the robot naming that key.
[[noreturn]] void fail_at(const YamlNode& robot, const char* block, const char* key, const std::string& problem) {
  if (const auto node = find_in(robot, block, key)) node->fail(problem);
  throw InputError(robot.file(), robot.line(), robot.key() + "." + block + "." + key, "the default " + problem);
}

bool valid_robot_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

RobotSpec read_robot(const YamlNode& node, int steps_per_second) {
  node.expect_keys({"name", "start", "goals", "filter", "tracking_sigma", "body", "drive", "lidar", "camera", "odometry"});
  RobotSpec robot;
  const YamlNode name = node["name"];
  robot.name = name.as_string();
  if (!valid_robot_name(robot.name)) name.fail("expected a name of letters, digits, '_' or '-', got '" + robot.name + "'");

  const auto start = node["start"].as_numbers(3);
  robot.start = {start[0], start[1], start[2]};
  const YamlNode goals = node["goals"];
  for (const YamlNode& goal : goals.elements()) robot.goals.push_back(goal.as_vec2());
  if (robot.goals.empty()) goals.fail("expected at least one goal [x, y]");

  if (const auto filter = node.find("filter")) {
    const std::string mode = filter->as_choice({"global", "tracking", "delocalized"});
    for (const auto& [text, value] : kFilterNames) {
      if (mode == text) robot.filter_init = value;
    }
  }
  if (const auto sigma = node.find("tracking_sigma")) robot.tracking_sigma = read_triple(*sigma, Bound::kPositive);

  if (const auto body = node.find("body")) {
    body->expect_keys({"length_m", "width_m", "mass_kg", "max_speed_mps", "max_accel_mps2", "max_omega_radps", "max_alpha_radps2"});
    auto& b = robot.body;
    read(*body, "length_m", Bound::kPositive, b.length_m);
    read(*body, "width_m", Bound::kPositive, b.width_m);
    read(*body, "mass_kg", Bound::kPositive, b.mass_kg);
    read(*body, "max_speed_mps", Bound::kPositive, b.max_speed_mps);
    read(*body, "max_accel_mps2", Bound::kPositive, b.max_accel_mps2);
    read(*body, "max_omega_radps", Bound::kPositive, b.max_omega_radps);
    read(*body, "max_alpha_radps2", Bound::kPositive, b.max_alpha_radps2);
  }
  if (const auto drive = node.find("drive")) {
    drive->expect_keys({"cruise_speed_mps", "lookahead_m", "goal_tolerance_m", "heading_gain", "yield_distance_m", "yield_half_angle_rad",
                        "max_wait_s", "clearance_m"});
    auto& d = robot.drive;
    read(*drive, "cruise_speed_mps", Bound::kPositive, d.cruise_speed_mps);
    read(*drive, "lookahead_m", Bound::kPositive, d.lookahead_m);
    read(*drive, "goal_tolerance_m", Bound::kPositive, d.goal_tolerance_m);
    read(*drive, "heading_gain", Bound::kPositive, d.heading_gain);
    read(*drive, "yield_distance_m", Bound::kNonNegative, d.yield_distance_m);
    if (const auto angle = drive->find("yield_half_angle_rad")) {
      d.yield_half_angle_rad = angle->as_double();
      if (!(d.yield_half_angle_rad > 0.0 && d.yield_half_angle_rad <= std::numbers::pi)) {
        angle->fail("expected an angle in (0, pi] rad, got " + angle->as_string());
      }
    }
    read(*drive, "max_wait_s", Bound::kNonNegative, d.max_wait_s);
    read(*drive, "clearance_m", Bound::kPositive, d.clearance_m);
  }
  if (const auto lidar = node.find("lidar")) {
    lidar->expect_keys({"beams", "fov_deg", "fov_rad", "range_max_m", "rate_hz", "noise_m"});
    auto& l = robot.lidar;
    if (const auto beams = lidar->find("beams")) l.beams = static_cast<int>(beams->as_int(1, kMaxBeams));
    read_fov(*lidar, l.fov_rad);
    read(*lidar, "range_max_m", Bound::kPositive, l.range_max_m);
    read_rate(*lidar, "rate_hz", l.rate_hz);
    read(*lidar, "noise_m", Bound::kNonNegative, l.noise_m);
  }
  if (const auto camera = node.find("camera")) {
    camera->expect_keys({"enabled", "fov_deg", "fov_rad", "range_max_m", "rate_hz", "sigma_range_rel", "sigma_bearing_rad"});
    auto& c = robot.camera;
    robot.camera_enabled = camera->get_bool("enabled", robot.camera_enabled);
    read_fov(*camera, c.fov_rad);
    read(*camera, "range_max_m", Bound::kPositive, c.range_max_m);
    read_rate(*camera, "rate_hz", c.rate_hz);
    read(*camera, "sigma_range_rel", Bound::kNonNegative, c.noise.sigma_range_rel);
    read(*camera, "sigma_bearing_rad", Bound::kNonNegative, c.noise.sigma_bearing_rad);
  }
  if (const auto odometry = node.find("odometry")) {
    odometry->expect_keys({"alpha"});
    if (const auto alpha = odometry->find("alpha")) robot.odometry.alpha = read_triple(*alpha, Bound::kNonNegative);
  }

  // Checks across keys; defaults take part, so a problem may be with a key the file omits.
  for (const auto& [block, rate_hz] : {std::pair{"lidar", robot.lidar.rate_hz}, std::pair{"camera", robot.camera.rate_hz}}) {
    if (steps_per_second % rate_hz != 0) {
      fail_at(node, block, "rate_hz",
              std::to_string(rate_hz) + " Hz does not divide steps_per_second (" + std::to_string(steps_per_second) + ")");
    }
  }
  if (robot.drive.cruise_speed_mps > robot.body.max_speed_mps) {
    const std::string cruise = number_text(robot.drive.cruise_speed_mps);
    const std::string max_speed = number_text(robot.body.max_speed_mps);
    if (const auto n = find_in(node, "drive", "cruise_speed_mps"))
      n->fail(cruise + " m/s is above body.max_speed_mps (" + max_speed + " m/s)");
    if (const auto n = find_in(node, "body", "max_speed_mps"))
      n->fail(max_speed + " m/s is below drive.cruise_speed_mps (" + cruise + " m/s)");
    fail_at(node, "drive", "cruise_speed_mps", cruise + " m/s is above body.max_speed_mps (" + max_speed + " m/s)");
  }
  return robot;
}

/// `environment` as a map file path: a bundled environment, or relative to `base_dir`.
std::string resolve_environment(const std::string& environment, const std::string& base_dir) {
  const std::string bundled = world::resolve_map_path(environment);
  if (bundled != environment) return bundled;
  const std::filesystem::path path(environment);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

world::Map load_environment(const YamlNode& environment, const std::string& map_path) {
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(map_path, ignored)) {
    environment.fail("no map file '" + map_path + "' (expected env1, env2, env3 or a map path relative to the scenario file)");
  }
  try {
    return world::load_map(map_path);
  } catch (const InputError& e) {
    environment.fail(std::string("cannot load the map: ") + e.what());
  }
}

/// The map's free space at each robot's clearance, built once per clearance.
class FreeSpace {
 public:
  explicit FreeSpace(const world::OccupancyGrid& grid) : grid_(grid) {}

  const world::OccupancyGrid& grid() const { return grid_; }
  const world::Traversability& at(double clearance_m) { return spaces_.try_emplace(clearance_m, grid_, clearance_m).first->second; }
  /// Distance from the cell to the nearest non-free cell's edge, m (computed on first use).
  double distance_to_non_free_m(world::CellIndex c) {
    if (!field_) field_ = world::compute_distance_field(grid_, world::Obstacles::kNotFree);
    return std::max(0.0, static_cast<double>(field_->at(c)) - 0.5 * grid_.resolution_m);
  }

 private:
  const world::OccupancyGrid& grid_;
  std::map<double, world::Traversability> spaces_;
  std::optional<world::DistanceField> field_;
};

/// Fails unless `p` is in a free cell at least `clearance_m` from every non-free cell.
void check_position(const YamlNode& node, const Eigen::Vector2d& p, double clearance_m, FreeSpace& space) {
  const world::OccupancyGrid& grid = space.grid();
  const world::CellIndex c = grid.cell_at(p);
  if (!grid.contains(c)) {
    const Eigen::Vector2d hi = grid.max_corner_m();
    node.fail(point_text(p) + " is outside the map, which covers x in [" + number_text(grid.origin_m.x()) + ", " + number_text(hi.x()) +
              "] and y in [" + number_text(grid.origin_m.y()) + ", " + number_text(hi.y()) + "] m");
  }
  const world::Cell cell = grid.at(c);
  if (cell == world::Cell::kOccupied) node.fail(point_text(p) + " is in a wall or obstacle (an occupied cell)");
  if (cell == world::Cell::kUnknown) node.fail(point_text(p) + " is in unknown space");
  if (cell != world::Cell::kFree) {
    node.fail(point_text(p) + " is in a cell of occupancy " + std::to_string(static_cast<int>(cell)) + ", neither free nor occupied");
  }
  if (!space.at(clearance_m).passable(c)) {
    std::ostringstream distance;
    distance.precision(3);
    distance << space.distance_to_non_free_m(c);
    node.fail(point_text(p) + " is closer than drive.clearance_m (" + number_text(clearance_m) +
              " m) to a wall or unknown space: the nearest non-free cell is about " + distance.str() + " m away");
  }
}

LoadedScenario read_scenario(const YamlNode& root, const std::string& file, const std::string& base_dir) {
  root.expect_unique_keys();
  const YamlNode format = root["format"];
  if (format.as_string() != "cmcl-scenario") format.fail("expected 'cmcl-scenario', got '" + format.as_string() + "'");
  root["version"].as_int(1, 1);
  root.expect_keys(
      {"format", "version", "name", "environment", "seed", "duration_s", "steps_per_second", "particles", "channel", "robots"});

  LoadedScenario out;
  Scenario& s = out.scenario;
  s.file = file;
  if (const auto name = root.find("name")) {
    s.name = name->as_string();
    const bool control =
        std::any_of(s.name.begin(), s.name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
    if (s.name.empty() || control) name->fail("expected a non-empty name on one line");
  } else {
    s.name = std::filesystem::path(file).stem().string();
  }
  const YamlNode environment = root["environment"];
  s.environment = environment.as_string();
  if (s.environment.empty()) environment.fail("expected env1, env2, env3 or a map path, got ''");
  s.seed = root["seed"].as_uint64();
  s.duration_s = bounded(root["duration_s"], Bound::kPositive);
  if (const auto steps = root.find("steps_per_second")) s.steps_per_second = static_cast<int>(steps->as_int(1, kMaxStepsPerSecond));
  if (const auto particles = root.find("particles")) s.particles = static_cast<int>(particles->as_int(1, kMaxParticles));
  if (const auto channel = root.find("channel")) {
    channel->expect_keys({"latency_s", "drop_probability", "bandwidth_bps"});
    read(*channel, "latency_s", Bound::kNonNegative, s.channel.latency_s);
    if (const auto drop = channel->find("drop_probability")) s.channel.drop_probability = drop->as_double(0.0, 1.0);
    read(*channel, "bandwidth_bps", Bound::kNonNegative, s.channel.bandwidth_bps);
  }

  const YamlNode robots = root["robots"];
  const std::vector<YamlNode> robot_nodes = robots.elements();
  if (robot_nodes.empty()) robots.fail("expected at least one robot");
  for (std::size_t i = 0; i < robot_nodes.size(); ++i) {
    RobotSpec robot = read_robot(robot_nodes[i], s.steps_per_second);
    for (std::size_t j = 0; j < i; ++j) {
      if (s.robots[j].name == robot.name) {
        robot_nodes[i]["name"].fail("duplicate robot name '" + robot.name + "', also robots[" + std::to_string(j) + "]");
      }
    }
    s.robots.push_back(std::move(robot));
  }

  // The map, then every start and goal on it.
  s.map_path = resolve_environment(s.environment, base_dir);
  out.map = load_environment(environment, s.map_path);
  FreeSpace space(out.map.grid);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& robot = s.robots[i];
    const double clearance = robot.drive.clearance_m;
    const YamlNode start = robot_nodes[i]["start"];
    check_position(start, robot.start.translation(), clearance, space);
    const world::Traversability& passable = space.at(clearance);
    const int region = passable.region(out.map.grid.cell_at(robot.start.translation()));
    const std::vector<YamlNode> goals = robot_nodes[i]["goals"].elements();
    for (std::size_t g = 0; g < robot.goals.size(); ++g) {
      check_position(goals[g], robot.goals[g], clearance, space);
      if (passable.region(out.map.grid.cell_at(robot.goals[g])) != region) {
        goals[g].fail(point_text(robot.goals[g]) + " is not reachable from the start: it lies in another free region than " + start.key() +
                      " at drive.clearance_m " + number_text(clearance) + " m");
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Writing

/// A YAML scalar: plain when it is safe, else double-quoted with escapes.
std::string text_scalar(const std::string& s) {
  const auto plain_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '/' || c == '-';
  };
  const bool plain = !s.empty() && s[0] != '-' && std::all_of(s.begin(), s.end(), plain_char) && s != "null" && s != "Null" && s != "NULL";
  if (plain) return s;
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      constexpr const char* kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string list_text(std::initializer_list<double> values) {
  std::string out = "[";
  for (const double v : values) out += (out.size() > 1 ? ", " : "") + number_text(v);
  return out + "]";
}

/// `fov_deg: D` with the shortest D that converts back to exactly `fov_rad`, else `fov_rad: R`.
std::string fov_text(double fov_rad) {
  std::optional<std::string> best;
  const auto consider = [&](double d) {
    if (!(d > 0.0 && d <= kFullCircleDeg) || degrees_to_radians(d) != fov_rad) return;
    std::string t = number_text(d);
    if (!best || t.size() < best->size()) best = std::move(t);
  };
  // The conversion errs by about an ulp, so an exact preimage, if any, lies within a few ulps.
  const double estimate = fov_rad * 180.0 / std::numbers::pi;
  double up = estimate;
  double down = estimate;
  for (int k = 0; k < 8; ++k) {
    consider(up);
    consider(down);
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
  }
  return best ? "fov_deg: " + *best : "fov_rad: " + number_text(fov_rad);
}

void write_robot(std::ostream& out, const RobotSpec& r) {
  const auto n = number_text;
  out << "  - name: " << text_scalar(r.name) << "\n";
  out << "    start: " << list_text({r.start.x, r.start.y, r.start.theta}) << "\n";
  out << "    goals: [";
  for (std::size_t i = 0; i < r.goals.size(); ++i) out << (i ? ", " : "") << list_text({r.goals[i].x(), r.goals[i].y()});
  out << "]\n";
  for (const auto& [text, value] : kFilterNames) {
    if (value == r.filter_init) out << "    filter: " << text << "\n";
  }
  out << "    tracking_sigma: " << list_text({r.tracking_sigma[0], r.tracking_sigma[1], r.tracking_sigma[2]}) << "\n";
  const auto& b = r.body;
  out << "    body: {length_m: " << n(b.length_m) << ", width_m: " << n(b.width_m) << ", mass_kg: " << n(b.mass_kg)
      << ", max_speed_mps: " << n(b.max_speed_mps) << ", max_accel_mps2: " << n(b.max_accel_mps2)
      << ", max_omega_radps: " << n(b.max_omega_radps) << ", max_alpha_radps2: " << n(b.max_alpha_radps2) << "}\n";
  const auto& d = r.drive;
  out << "    drive: {cruise_speed_mps: " << n(d.cruise_speed_mps) << ", lookahead_m: " << n(d.lookahead_m)
      << ", goal_tolerance_m: " << n(d.goal_tolerance_m) << ", heading_gain: " << n(d.heading_gain)
      << ", yield_distance_m: " << n(d.yield_distance_m) << ", yield_half_angle_rad: " << n(d.yield_half_angle_rad)
      << ", max_wait_s: " << n(d.max_wait_s) << ", clearance_m: " << n(d.clearance_m) << "}\n";
  const auto& l = r.lidar;
  out << "    lidar: {beams: " << l.beams << ", " << fov_text(l.fov_rad) << ", range_max_m: " << n(l.range_max_m)
      << ", rate_hz: " << l.rate_hz << ", noise_m: " << n(l.noise_m) << "}\n";
  const auto& c = r.camera;
  out << "    camera: {enabled: " << (r.camera_enabled ? "true" : "false") << ", " << fov_text(c.fov_rad)
      << ", range_max_m: " << n(c.range_max_m) << ", rate_hz: " << c.rate_hz << ", sigma_range_rel: " << n(c.noise.sigma_range_rel)
      << ", sigma_bearing_rad: " << n(c.noise.sigma_bearing_rad) << "}\n";
  const auto& a = r.odometry.alpha;
  out << "    odometry: {alpha: " << list_text({a[0], a[1], a[2]}) << "}\n";
}

}  // namespace

double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

LoadedScenario load_scenario_and_map(const std::string& path) {
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return read_scenario(YamlNode::load_file(path), path, base_dir);
}

Scenario load_scenario(const std::string& path) { return load_scenario_and_map(path).scenario; }

Scenario load_scenario_string(const std::string& text, const std::string& file, const std::string& base_dir) {
  return read_scenario(YamlNode::load_string(text, file), file, base_dir).scenario;
}

std::string write_scenario(const Scenario& s) {
  std::ostringstream out;
  out << "format: cmcl-scenario\nversion: 1\n";
  if (!s.name.empty()) out << "name: " << text_scalar(s.name) << "\n";
  out << "environment: " << text_scalar(s.environment) << "\n";
  out << "seed: " << std::to_string(s.seed) << "\n";
  out << "duration_s: " << number_text(s.duration_s) << "\n";
  out << "steps_per_second: " << std::to_string(s.steps_per_second) << "\n";
  if (s.particles != 0) out << "particles: " << std::to_string(s.particles) << "\n";
  if (s.channel != ChannelSpec{}) {
    out << "channel: {latency_s: " << number_text(s.channel.latency_s) << ", drop_probability: " << number_text(s.channel.drop_probability)
        << ", bandwidth_bps: " << number_text(s.channel.bandwidth_bps) << "}\n";
  }
  out << "robots:\n";
  for (const RobotSpec& robot : s.robots) write_robot(out, robot);
  return out.str();
}

void save_scenario(const Scenario& scenario, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot write file");
  out << write_scenario(scenario);
  out.close();
  if (!out) throw InputError(path, "", "cannot write file");
}

int particle_count(const Scenario& scenario) {
  if (scenario.particles > 0) return scenario.particles;
  return scenario.environment == "env3" ? 2000 : 10000;
}

}  // namespace cmcl::scenarios
