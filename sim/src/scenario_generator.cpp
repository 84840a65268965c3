#include "cmcl/sim/scenario_generator.hpp"

#include "cmcl/localization/estimate.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/simulation.hpp"
#include "cmcl/world/box2d_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace cmcl::sim {
namespace {

using localization::Pose2;
using localization::Rng;

/// Counts A's detections of B; the scenario's only observer is robot 0.
class DetectionCounter final : public EventSink {
 public:
  void on_detection(std::int64_t, const Detection& d) override { count += d.observer == 0 && d.target == 1; }
  int count = 0;
};

/// A's belief when it first detects B, in a run with the scenario seed: single-robot MCL, which is
/// every method's A up to then (nothing has reached A). Nothing when A never detects B.
struct FirstSighting {
  localization::BeliefShape shape;
  double weight_near_truth = 0.0;  ///< within 1 m of A's true position
};
std::optional<FirstSighting> observer_at_first_detection(const SimWorld& world, const localization::LocalizationMap& map) {
  const scenarios::Scenario& s = world.scenario();
  RunnerConfig config;
  config.filter.particles = scenarios::particle_count(s);
  config.filter.beam.z_rand = s.observation.z_rand;
  LocalizationRunner runner(s, map, config, s.seed);
  Simulation sim(world, s.seed);
  DetectionCounter counter;
  FanOut both({&runner, &counter});
  sim.start(both);
  while (counter.count == 0 && sim.step(both)) {
  }
  if (counter.count == 0) return std::nullopt;
  const localization::ParticleSet& particles = runner.filter(0).particles();
  FirstSighting out{localization::belief_shape(particles), 0.0};
  const Eigen::Vector2d truth = sim.true_pose(0).translation();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if ((Eigen::Vector2d(particles.x[i], particles.y[i]) - truth).norm() <= 1.0) out.weight_near_truth += particles.weight[i];
  }
  return out;
}

/// Point and direction at arc length `s` of a polyline.
std::pair<Eigen::Vector2d, double> along(const std::vector<Eigen::Vector2d>& path, double s) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    const double len = d.norm();
    if (s <= len || i + 1 == path.size()) {
      const double t = len > 0 ? std::min(s / len, 1.0) : 0.0;
      return {path[i - 1] + t * d, std::atan2(d.y(), d.x())};
    }
    s -= len;
  }
  return {path.front(), 0.0};
}

double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1], ab = path[i] - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

/// A random goal in the region of `from` whose path is at least `min_len` long (or the farthest
/// of the samples tried when the region is too small for that).
std::optional<world::Path> random_leg(const world::Traversability& space, const Eigen::Vector2d& from, double min_len, Rng& rng) {
  std::optional<world::Path> best;
  const int region = space.region(space.grid().cell_at(from));
  for (int attempt = 0; attempt < 40; ++attempt) {
    const Eigen::Vector2d goal = world::sample_passable(space, [&] { return rng.uniform01(); });
    if (space.region(space.grid().cell_at(goal)) != region) continue;
    auto path = world::plan_path(space, from, goal);
    if (!path) continue;
    if (path->length_m >= min_len) return path;
    if (!best || path->length_m > best->length_m) best = std::move(path);
  }
  return best && best->length_m >= 0.5 * min_len ? best : std::nullopt;
}

/// Rounded to `step`, so the written files stay readable (the candidate is simulated rounded).
double rounded(double v, double step) { return std::round(v / step) * step; }
Eigen::Vector2d rounded(const Eigen::Vector2d& p) { return {rounded(p.x(), 1e-3), rounded(p.y(), 1e-3)}; }

/// A tour of `legs` random legs from `from`; nothing when one cannot be found.
std::optional<world::Path> random_tour(const world::Traversability& space, const Eigen::Vector2d& from, double min_len, int legs, Rng& rng,
                                       std::vector<Eigen::Vector2d>& goals) {
  world::Path tour;
  tour.waypoints_m.push_back(from);
  goals.clear();
  Eigen::Vector2d at = from;
  for (int k = 0; k < legs; ++k) {
    auto leg = random_leg(space, at, min_len, rng);
    if (!leg) return std::nullopt;
    const Eigen::Vector2d goal = rounded(leg->waypoints_m.back());
    if (!space.passable(goal)) return std::nullopt;  // rounding left the free space
    leg = world::plan_path(space, at, goal);
    if (!leg) return std::nullopt;
    tour.waypoints_m.insert(tour.waypoints_m.end(), leg->waypoints_m.begin() + 1, leg->waypoints_m.end());
    tour.length_m += leg->length_m;
    goals.push_back(goal);
    at = goal;
  }
  return tour;
}

}  // namespace

std::vector<scenarios::Scenario> generate_scenarios(const GeneratorConfig& config, const std::function<void(int, int)>& progress) {
  const std::string map_path = world::resolve_map_path(config.environment);
  auto map = std::make_shared<const world::Map>(world::load_map(map_path));
  const scenarios::RobotSpec defaults;
  const world::Traversability space(map->grid, defaults.drive.clearance_m);
  if (space.passable_cells().empty()) throw std::runtime_error(map_path + ": no free space with the robots' clearance");
  std::optional<localization::LocalizationMap> filter_map;
  if (config.min_modes > 0) filter_map.emplace(make_localization_map(map->grid));
  b2World statics(b2Vec2(0, 0));
  world::add_static_geometry(statics, *map);
  const std::string prefix =
      scenarios::to_name(config.name_prefix.empty() ? std::filesystem::path(map_path).stem().string() : config.name_prefix);

  std::vector<scenarios::Scenario> out;
  for (int index = 0; index < config.count; ++index) {
    Rng rng = Rng::stream(config.seed, "generator", static_cast<std::uint64_t>(index));
    bool found = false;
    // Why candidates were turned down, for the message when none is kept.
    std::map<std::string, int> rejected;
    const auto reject = [&](const char* why) { ++rejected[why]; };
    for (int attempt = 0; attempt < config.max_attempts && !found; ++attempt) {
      // Robot A: random start, random goal, shortest path.
      const Eigen::Vector2d a_start = rounded(world::sample_passable(space, [&] { return rng.uniform01(); }));
      if (const auto& box = config.start_box;
          box && (a_start.x() < (*box)[0] || a_start.y() < (*box)[1] || a_start.x() > (*box)[2] || a_start.y() > (*box)[3])) {
        reject("A's start outside --start-box");
        continue;
      }
      std::vector<Eigen::Vector2d> a_goals, b_goals;
      const auto a_leg = random_tour(space, a_start, config.min_path_m, config.goals, rng, a_goals);
      if (!a_leg) {
        reject("no tour for A");
        continue;
      }
      const auto& a_path = a_leg->waypoints_m;

      // Robot B: seen from a random point of A's path, inside A's field of view and range.
      const auto [a_at, a_heading] = along(a_path, rng.uniform(0.0, 0.8 * a_leg->length_m));
      const double half_fov = 0.5 * defaults.camera.fov_rad * 0.8;
      const double range = rng.uniform(config.b_min_range_m, config.b_max_range_m);
      const double bearing = a_heading + rng.uniform(-half_fov, half_fov);
      const Eigen::Vector2d b_start = rounded(Eigen::Vector2d(a_at + range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing))));
      if (!space.passable(b_start) || space.region(space.grid().cell_at(b_start)) != space.region(space.grid().cell_at(a_start)) ||
          world::cast_ray_closest(statics, a_at, b_start) || distance_to_path(b_start, a_path) < config.b_path_gap_m) {
        reject("no place for B in A's view");  // not free, another region, behind a wall or on A's path
        continue;
      }
      const auto b_leg = random_tour(space, b_start, config.b_min_path_m, config.goals, rng, b_goals);
      if (!b_leg) {
        reject("no tour for B");
        continue;
      }

      scenarios::Scenario s;
      s.name = prefix + "_" + (index < 10 ? "0" : "") + std::to_string(index);
      s.group = config.group;
      s.environment = config.environment;
      s.map_path = map_path;
      s.seed = Rng::stream(config.seed, "scenario seed", static_cast<std::uint64_t>(index))() >> 32;
      const double longest = std::max(a_leg->length_m, b_leg->length_m);
      s.duration_s = std::ceil(1.5 * longest / defaults.drive.cruise_speed_mps + 20.0);
      scenarios::RobotSpec a = defaults, b = defaults;
      a.name = "A";
      const double a_theta = std::atan2(a_path[1].y() - a_path[0].y(), a_path[1].x() - a_path[0].x());
      a.start = {a_start.x(), a_start.y(), rounded(a_theta, 1e-4)};
      a.goals = a_goals;
      a.filter_init = config.observer_filter;
      b.name = "B";
      b.start = {b_start.x(), b_start.y(), rounded(rng.uniform(-M_PI, M_PI), 1e-4)};
      b.goals = b_goals;
      b.filter_init = scenarios::FilterInit::kDelocalized;
      b.camera_enabled = false;  // as in the paper, only A observes
      s.robots = {a, b};

      // Keep it only if the simulated run has A detect B often enough and both arrive.
      const SimWorld world(s, map);
      Simulation sim(world, s.seed);
      DetectionCounter counter;
      sim.run(counter);
      if (counter.count < config.min_detections || !sim.follower(0).done() || !sim.follower(1).done()) {
        reject("too few detections, or a robot not arriving");
        continue;
      }
      if (filter_map) {
        const auto seen = observer_at_first_detection(world, *filter_map);
        if (!seen || seen->shape.modes < config.min_modes || seen->weight_near_truth < 0.05) {
          reject("A's belief not multimodal at its first detection");
          continue;
        }
      }
      out.push_back(std::move(s));
      found = true;
    }
    if (!found) {
      std::string why;
      for (const auto& [reason, count] : rejected) why += (why.empty() ? "" : ", ") + reason + ": " + std::to_string(count);
      throw std::runtime_error("no scenario found in " + std::to_string(config.max_attempts) + " candidates on " + map_path +
                               " (turned down: " + why + ")");
    }
    if (progress) progress(index + 1, config.count);
  }
  return out;
}

}  // namespace cmcl::sim
