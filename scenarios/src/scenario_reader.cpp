#include "cmcl/scenarios/scenario_io.hpp"

#include "cmcl/localization/beam_end_model.hpp"
#include "cmcl/world/distance_field.hpp"
#include "cmcl/world/geometry.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/world/planner.hpp"
#include "cmcl/world/yaml_reader.hpp"
#include "scenario_schema.hpp"
#include "scenario_settings.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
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

using schema::number_text;

/// Polygons of the world: coordinates within this of the origin, every side at least this long.
constexpr double kMaxCoordinateM = 1e5;
constexpr double kMinPolygonSideM = 0.01;
using schema::Presence;
using schema::Range;

std::string point_text(const Eigen::Vector2d& p) { return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ")"; }

// ---------------------------------------------------------------------------------------------
// Reading

/// The keys a block allows, in the schema's order.
struct KeyList {
  std::vector<const char*> keys;

  // clang-format off
  template <class... A> void constant(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void text(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void seed(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void number(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void integer(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void numbers(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void pose(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void points(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void choice(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void flag(const char* key, A&&...) { keys.push_back(key); }
  template <class Fields, class... A> void list(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void fov(A&&...) { keys.insert(keys.end(), {"fov_deg", "fov_rad"}); }
  template <class... A> void sectors(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void hypotheses(const char* key, A&&...) { keys.push_back(key); }
  template <class... A> void polygons(const char* key, A&&...) { keys.push_back(key); }
  template <class Block, class Owner> void block(Owner&) { keys.push_back(Block::kKey); }
  // clang-format on
};

template <class Fields, class Owner>
const std::vector<const char*>& keys_of() {
  static const std::vector<const char*> keys = [] {
    KeyList list;
    Owner owner{};
    Fields::fields(list, owner);
    return list.keys;
  }();
  return keys;
}

/// Reads the keys of one YAML map into a struct, as the schema lists them. The map's keys are
/// checked against the schema at the first field after the constants, so a file of another
/// format is reported as such rather than by its first unknown key.
class Reader {
 public:
  Reader(const YamlNode& node, const std::vector<const char*>& allowed) : node_(node), allowed_(allowed) {}

  void constant(const char* key, const char* text) {
    const YamlNode node = node_[key];
    if (node.as_string() != text) node.fail(std::string("expected '") + text + "', got '" + node.as_string() + "'");
  }
  void constant(const char* key, int value) { node_[key].as_int(value, value); }

  void text(const char* key, std::string& value, Presence presence) {
    if (const auto node = child(key, presence)) value = node->as_string();
  }
  void seed(const char* key, std::uint64_t& value) { value = child(key, Presence::kRequired)->as_uint64(); }
  void number(const char* key, double& value, Range range, Presence presence) {
    if (const auto node = child(key, presence)) value = in_range(*node, range);
  }
  void integer(const char* key, int& value, int lo, int hi, Presence presence) {
    if (const auto node = child(key, presence)) value = static_cast<int>(node->as_int(lo, hi));
  }
  void numbers(const char* key, std::array<double, 3>& value, Range range, Presence presence) {
    const auto node = child(key, presence);
    if (!node) return;
    node->as_numbers(3);
    const auto items = node->elements();
    for (std::size_t i = 0; i < value.size(); ++i) value[i] = in_range(items[i], range);
  }
  void pose(const char* key, Pose2& value) {
    const auto xyt = child(key, Presence::kRequired)->as_numbers(3);
    value = {xyt[0], xyt[1], xyt[2]};
  }
  void points(const char* key, std::vector<Eigen::Vector2d>& value, std::size_t min, const char* what) {
    const auto node = child(key, Presence::kRequired);
    for (const YamlNode& point : node->elements()) value.push_back(point.as_vec2());
    if (value.size() < min) node->fail(std::string("expected at least ") + what + " [x, y]");
  }
  template <class Enum, std::size_t N>
  void choice(const char* key, Enum& value, const std::array<std::pair<const char*, Enum>, N>& names, Presence = Presence::kOptional) {
    const auto node = child(key, Presence::kOptional);
    if (!node) return;
    const std::string given = node->as_string();
    std::string list;
    for (const auto& [name, v] : names) {
      if (given == name) {
        value = v;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    node->fail("expected one of " + list + ", got '" + given + "'");
  }
  void fov(double& fov_rad) {
    const auto deg = child("fov_deg", Presence::kOptional);
    const auto rad = node_.find("fov_rad");
    if (deg && rad) rad->fail("give fov_deg or fov_rad, not both");
    if (deg) fov_rad = degrees_to_radians(in_range(*deg, schema::kFovDeg));
    if (rad) fov_rad = in_range(*rad, schema::kFovRad);
  }
  void flag(const char* key, bool& value) {
    if (const auto node = child(key, Presence::kOptional)) value = node->as_bool();
  }
  void sectors(const char* key, std::vector<robots::AngleSector>& value) {
    const auto node = child(key, Presence::kOptional);
    if (!node) return;
    for (const YamlNode& item : node->elements()) {
      const auto ends = item.as_numbers(2);
      for (const YamlNode& end : item.elements()) in_range(end, schema::kSectorEndDeg);
      if (ends[0] == ends[1])
        item.fail("expected [from, to] with two different angles (degrees, counter-clockwise), got [" + number_text(ends[0]) + ", " +
                  number_text(ends[1]) + "]");
      value.push_back({ends[0], ends[1]});
    }
  }
  void hypotheses(const char* key, std::vector<PoseHypothesis>& value) {
    const auto node = child(key, Presence::kOptional);
    if (!node) return;
    for (const YamlNode& item : node->elements()) {
      const auto v = item.as_numbers(4);
      if (!(v[3] > 0.0)) item.elements()[3].fail("expected a weight > 0, got " + number_text(v[3]));
      value.push_back({{v[0], v[1], v[2]}, v[3]});
    }
    if (value.empty()) node->fail("expected at least one hypothesis [x, y, theta, weight]");
  }
  void polygons(const char* key, std::vector<std::vector<Eigen::Vector2d>>& value) {
    const auto node = child(key, Presence::kOptional);
    if (!node) return;
    for (const YamlNode& item : node->elements()) {
      std::vector<Eigen::Vector2d> polygon;
      for (const YamlNode& point : item.elements()) {
        polygon.push_back(point.as_vec2());
        if (!(polygon.back().cwiseAbs().maxCoeff() <= kMaxCoordinateM)) {
          point.fail("expected coordinates within +-1e5 m, got " + point_text(polygon.back()));
        }
      }
      if (polygon.size() < 3 || polygon.size() > 8) {
        item.fail("expected a convex polygon of 3 to 8 points [x, y], got " + std::to_string(polygon.size()) + " points");
      }
      // Box2D welds points closer than its linear slop (5 mm): every side at least twice that.
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        if ((polygon[k] - polygon[(k + 1) % polygon.size()]).norm() < kMinPolygonSideM) {
          item.fail("a side of " + number_text(std::round((polygon[k] - polygon[(k + 1) % polygon.size()]).norm() * 1e4) / 1e4) +
                    " m, expected every side at least 0.01 m (the physics merges closer points)");
        }
      }
      // Kept counter-clockwise, as the physics and the pictures take polygons.
      if (world::signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
      if (!world::is_convex(polygon) || world::signed_area(polygon) < 1e-6) {
        item.fail("expected a convex polygon with an area, its points in order around it");
      }
      value.push_back(std::move(polygon));
    }
  }
  template <class Block, class Owner>
  void block(Owner& owner) {
    const auto node = child(Block::kKey, Presence::kOptional);
    if (!node) return;
    if constexpr (requires { Block::set_all(owner); }) {
      // A block of switches may be the one word that turns them all on.
      if (node->is_scalar()) {
        if (node->as_string() != Block::kAll) node->fail(std::string("expected a map of switches or '") + Block::kAll + "'");
        Block::set_all(owner);
        return;
      }
    }
    Reader inner(*node, keys_of<Block, Owner>());
    Block::fields(inner, owner);
    inner.check_keys();
  }
  /// A list of maps; required when it needs at least one.
  template <class Fields, class T>
  void list(const char* key, std::vector<T>& value, std::size_t min, const char* what) {
    const auto node = child(key, min > 0 ? Presence::kRequired : Presence::kOptional);
    if (!node) return;
    for (const YamlNode& item_node : node->elements()) {
      Reader inner(item_node, keys_of<Fields, T>());
      T item;
      Fields::fields(inner, item);
      inner.check_keys();
      value.push_back(std::move(item));
    }
    if (value.size() < min) node->fail(std::string("expected at least ") + what);
  }

  /// Fails at the first key of the map that the schema does not list (once).
  void check_keys() {
    if (keys_checked_) return;
    keys_checked_ = true;
    node_.expect_keys(allowed_);
  }

 private:
  std::optional<YamlNode> child(const char* key, Presence presence) {
    check_keys();
    if (presence == Presence::kRequired) return node_[key];
    return node_.find(key);
  }

  static double in_range(const YamlNode& node, Range range) {
    const double v = node.as_double();
    if (!range.contains(v)) node.fail(std::string("expected ") + range.expected + ", got " + node.as_string());
    return v;
  }

  YamlNode node_;
  const std::vector<const char*>& allowed_;
  bool keys_checked_ = false;
};

std::optional<YamlNode> find_in(const YamlNode& robot, const char* block, const char* key) {
  const auto b = robot.find(block);
  return b ? b->find(key) : std::nullopt;
}

/// Fails at `block.key` of the robot when the file gives it, else at the robot naming that key.
[[noreturn]] void fail_at(const YamlNode& robot, const char* block, const char* key, const std::string& problem) {
  if (const auto node = find_in(robot, block, key)) node->fail(problem);
  throw InputError(robot.file(), robot.line(), robot.key() + "." + block + "." + key, "the default " + problem);
}

/// The checks across keys of one robot; defaults take part, so a problem may be with a key the
/// file omits.
void check_robot(const YamlNode& node, const RobotSpec& robot, int steps_per_second) {
  if (!is_name(robot.name)) node["name"].fail("expected a name of letters, digits, '_' or '-', got '" + robot.name + "'");
  for (const auto& [block, rate_hz] : {std::pair{"lidar", robot.lidar.rate_hz}, std::pair{"camera", robot.camera.rate_hz}}) {
    if (steps_per_second % rate_hz != 0) {
      fail_at(node, block, "rate_hz",
              std::to_string(rate_hz) + " Hz does not divide steps_per_second (" + std::to_string(steps_per_second) + ")");
    }
  }
  if (robot.filter_init == FilterInit::kHypotheses && robot.prior.empty()) {
    node["filter"].fail("hypotheses needs a prior: [[x, y, theta, weight], ...]");
  }
  if (robot.filter_init != FilterInit::kHypotheses && !robot.prior.empty()) {
    node["prior"].fail("a prior is used only with filter: hypotheses");
  }
  const robots::LidarConfig& lidar = robot.lidar;
  if (lidar.faults.dropout_probability + lidar.faults.max_range_probability + lidar.faults.short_return_probability > 1.0) {
    const char* last_given = "dropout_probability";
    for (const char* key : {"max_range_probability", "short_return_probability"}) {
      if (find_in(node, "lidar", key)) last_given = key;
    }
    fail_at(node, "lidar", last_given,
            "fault probabilities sum above 1 (dropout_probability + max_range_probability + short_return_probability: one beam has one "
            "fault at most)");
  }
  if (robot.camera.faults.false_detection_rate_hz > robot.camera.rate_hz) {
    fail_at(node, "camera", "false_detection_rate_hz",
            number_text(robot.camera.faults.false_detection_rate_hz) + " Hz is above camera.rate_hz (" +
                std::to_string(robot.camera.rate_hz) + " Hz): at most one phantom per frame");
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
/// Fails unless `p` is free on the map and at least `clearance_m` (the value of `clearance_key`)
/// from every non-free cell.
void check_position(const YamlNode& node, const Eigen::Vector2d& p, double clearance_m, const char* clearance_key, FreeSpace& space) {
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
    node.fail(point_text(p) + " is closer than " + clearance_key + " (" + number_text(clearance_m) +
              " m) to a wall or unknown space: the nearest non-free cell is about " + distance.str() + " m away");
  }
}

/// Fails unless a walker's loop (its points, then back to the first) keeps its radius from every
/// wall and unknown cell all along, checked every half cell.
void check_walker(const YamlNode& node, const WalkerSpec& walker, FreeSpace& space) {
  const YamlNode path = node["path"];
  const std::vector<YamlNode> points = path.elements();
  for (std::size_t i = 0; i < walker.path.size(); ++i) check_position(points[i], walker.path[i], walker.radius_m, "radius_m", space);
  const world::Traversability& passable = space.at(walker.radius_m);
  const double step = 0.5 * space.grid().resolution_m;
  for (std::size_t i = 0; i < walker.path.size(); ++i) {
    const Eigen::Vector2d a = walker.path[i], b = walker.path[(i + 1) % walker.path.size()];
    const int n = static_cast<int>(std::ceil((b - a).norm() / step));
    for (int k = 1; k < n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      if (passable.passable(p)) continue;
      const std::string problem = "the walk from " + point_text(a) + " to " + point_text(b) +
                                  " passes through a wall or closer than radius_m (" + number_text(walker.radius_m) + " m) to one, near " +
                                  point_text((100.0 * p).array().round() / 100.0);
      if (i + 1 < walker.path.size()) points[i + 1].fail(problem);
      path.fail(problem + " (the loop back to the first point)");
    }
  }
}

LoadedScenario read_scenario(const YamlNode& root, const std::string& file, const std::string& base_dir) {
  LoadedScenario out;
  Scenario& s = out.scenario;
  s.file = file;
  Reader reader(root, keys_of<schema::ScenarioFields, Scenario>());
  schema::ScenarioFields::fields(reader, s);
  reader.check_keys();

  // The name becomes file names and CSV fields: the characters of robot names only.
  if (const auto name = root.find("name")) {
    if (!is_name(s.name)) name->fail("expected a name of letters, digits, '_' or '-', got '" + s.name + "'");
  } else {
    s.name = std::filesystem::path(file).stem().string();
    if (!is_name(s.name)) {
      throw InputError(file, "name",
                       "the file name gives the scenario name '" + s.name +
                           "', which is not letters, digits, '_' or '-': give a name: or rename the file");
    }
  }
  if (const auto group = root.find("group"); group && !is_name(s.group)) {
    group->fail("expected a name of letters, digits, '_' or '-', got '" + s.group + "'");
  }
  if (s.steps_per_second % kSampleRateHz != 0) {
    const auto at = root.find("steps_per_second");
    const std::string problem = "expected a multiple of " + std::to_string(kSampleRateHz) + " (the metrics sample every robot at " +
                                std::to_string(kSampleRateHz) + " Hz), got " + std::to_string(s.steps_per_second);
    if (at) at->fail(problem);
    throw InputError(file, "steps_per_second", problem);
  }
  if (const std::string problem = particles_problem(particle_count(s), s.robots.size()); !problem.empty()) {
    const auto particles = root.find("particles");
    (particles ? *particles : root).fail(problem);
  }
  // Below 1 bit/s a message would stay on the link for longer than any run.
  if (const double b = s.channel.bandwidth_bps; b != 0.0 && b < 1.0) {
    root["channel"]["bandwidth_bps"].fail("expected 0 (unlimited) or a number in [1, 1e12] bit/s, got " + number_text(b));
  }
  if (const double z = s.observation.z_rand; z != 0.0 && (z < localization::kMinOutlierWeight || z >= 1.0)) {
    root["observation"]["z_rand"].fail("expected 0 or a number in [0.002, 1), got " + number_text(z));
  }
  if (const auto& k = s.compute.kld; k.max_particles > 0 && k.min_particles > k.max_particles) {
    root["compute"]["kld"]["min_particles"].fail("expected at most max_particles, " + std::to_string(k.max_particles) + ", got " +
                                                 std::to_string(k.min_particles));
  }
  // The tempered rule's exponent comes with it, and only with it.
  const bool tempered = s.exchange.fusion == localization::FusionRule::kTempered;
  if (tempered && s.exchange.fusion_beta == 0.0) root["exchange"]["fusion"].fail("tempered needs fusion_beta, in (0, 1]");
  if (!tempered && s.exchange.fusion_beta != 0.0)
    root["exchange"]["fusion_beta"].fail("fusion_beta is the exponent of fusion: tempered only");
  if (s.world.clutter.size_min_m > s.world.clutter.size_max_m) {
    const std::string problem =
        number_text(s.world.clutter.size_min_m) + " m is above size_max_m (" + number_text(s.world.clutter.size_max_m) + " m)";
    if (const auto at = root["world"]["clutter"].find("size_min_m")) at->fail(problem);
    root["world"]["clutter"]["size_max_m"].fail(number_text(s.world.clutter.size_max_m) + " m is below size_min_m (" +
                                                number_text(s.world.clutter.size_min_m) + " m)");
  }
  const YamlNode environment = root["environment"];
  if (s.environment.empty()) environment.fail("expected env1, env2, env3 or a map path, got ''");
  const std::vector<YamlNode> robot_nodes = root["robots"].elements();
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    check_robot(robot_nodes[i], s.robots[i], s.steps_per_second);
    for (std::size_t j = 0; j < i; ++j) {
      if (s.robots[j].name == s.robots[i].name) {
        robot_nodes[i]["name"].fail("duplicate robot name '" + s.robots[i].name + "', also robots[" + std::to_string(j) + "]");
      }
    }
  }

  // The map, then every start and goal on it.
  s.map_path = resolve_environment(s.environment, base_dir);
  out.map = load_environment(environment, s.map_path);
  if (s.world.wall_offset_sigma_m > 0.0 && !out.map.vector) {
    root["world"]["wall_offset_sigma_m"].fail("needs a cmcl-world map, whose walls are shapes to move; " + s.map_path +
                                              " is an occupancy grid");
  }
  if (!s.world.removed.empty() && !out.map.vector) {
    root["world"]["removed"].fail("needs a cmcl-world map, whose walls are shapes to cut; " + s.map_path + " is an occupancy grid");
  }
  FreeSpace space(out.map.grid);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& robot = s.robots[i];
    const double clearance = robot.drive.clearance_m;
    const YamlNode start = robot_nodes[i]["start"];
    check_position(start, robot.start.translation(), clearance, "drive.clearance_m", space);
    const world::Traversability& passable = space.at(clearance);
    const int region = passable.region(out.map.grid.cell_at(robot.start.translation()));
    const std::vector<YamlNode> goals = robot_nodes[i]["goals"].elements();
    for (std::size_t g = 0; g < robot.goals.size(); ++g) {
      check_position(goals[g], robot.goals[g], clearance, "drive.clearance_m", space);
      if (passable.region(out.map.grid.cell_at(robot.goals[g])) != region) {
        goals[g].fail(point_text(robot.goals[g]) + " is not reachable from the start: it lies in another free region than " + start.key() +
                      " at drive.clearance_m " + number_text(clearance) + " m");
      }
    }
  }
  if (!s.world.walkers.empty()) {
    const std::vector<YamlNode> walker_nodes = root["world"]["walkers"].elements();
    for (std::size_t i = 0; i < s.world.walkers.size(); ++i) {
      const WalkerSpec& walker = s.world.walkers[i];
      check_walker(walker_nodes[i], walker, space);
      // A walker starting on a robot would throw it aside at t = 0.
      for (const RobotSpec& robot : s.robots) {
        const double apart = walker.radius_m + 0.5 * std::hypot(robot.body.length_m, robot.body.width_m);
        if ((walker.path.front() - robot.start.translation()).norm() < apart) {
          walker_nodes[i]["path"].elements().front().fail("the walker starts less than " + number_text(std::round(100.0 * apart) / 100.0) +
                                                          " m (its radius and " + robot.name + "'s half diagonal) from " + robot.name +
                                                          "'s start");
        }
      }
    }
  }
  return out;
}

}  // namespace

double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

Scenario load_scenario(const std::string& path, const std::vector<Setting>& settings) {
  const YamlNode root = YamlNode::load_file(path);
  for (const Setting& setting : settings) apply_setting(root.raw(), setting, path);
  return read_scenario(root, path, std::filesystem::path(path).parent_path().string()).scenario;
}

LoadedScenario load_scenario_and_map(const std::string& path) {
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return read_scenario(YamlNode::load_file(path), path, base_dir);
}

Scenario load_scenario(const std::string& path) { return load_scenario_and_map(path).scenario; }

Scenario load_scenario_string(const std::string& text, const std::string& file, const std::string& base_dir) {
  return read_scenario(YamlNode::load_string(text, file), file, base_dir).scenario;
}

std::string particles_problem(int particles, std::size_t robots) {
  const double all = static_cast<double>(particles) * static_cast<double>(robots);
  if (all <= kMaxParticlesInAllFilters) return "";
  char gigabytes[32];
  std::snprintf(gigabytes, sizeof gigabytes, "%.1f", kBytesPerParticle * all / 1e9);
  return std::to_string(particles) + " particles for each of " + std::to_string(robots) + " robots need about " + gigabytes +
         " GB; at most 1.5e7 particles over all the filters of a run";
}

int particle_count(const Scenario& scenario) {
  if (scenario.particles > 0) return scenario.particles;
  return scenario.environment == "env3" ? 2000 : 10000;
}

}  // namespace cmcl::scenarios
