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

/// Counts the detections of every (observer, target) pair.
class DetectionCounter final : public EventSink {
 public:
  void on_detection(std::int64_t, const Detection& d) override { ++counts[{d.observer, d.target}]; }
  int count(int observer, int target) const {
    const auto it = counts.find({observer, target});
    return it == counts.end() ? 0 : it->second;
  }
  std::map<std::pair<int, int>, int> counts;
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
  while (counter.count(0, 1) == 0 && sim.step(both)) {
  }
  if (counter.count(0, 1) == 0) return std::nullopt;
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

/// What every candidate of one generation works on.
struct Generation {
  const GeneratorConfig& config;
  std::string map_path;
  std::shared_ptr<const world::Map> map;
  const world::Traversability& space;
  const b2World& statics;
  const localization::LocalizationMap* filter_map;  ///< for GeneratorConfig::min_modes
};

/// A start seen from the pose (at, heading): inside the observer's camera view (80 % of its field
/// of view), at a range in [b_min_range_m, b_max_range_m] and at least b_path_gap_m from `path`,
/// so that it does not block it; in the region of `region_of`. Nothing when the point drawn is not
/// free, in another region or behind a wall.
std::optional<Eigen::Vector2d> start_seen_from(const Generation& g, const Eigen::Vector2d& at, double heading, const world::Path& path,
                                               const Eigen::Vector2d& region_of, Rng& rng) {
  const GeneratorConfig& config = g.config;
  const scenarios::RobotSpec defaults;
  const double half_fov = 0.5 * defaults.camera.fov_rad * 0.8;
  const double range = rng.uniform(config.b_min_range_m, config.b_max_range_m);
  const double bearing = heading + rng.uniform(-half_fov, half_fov);
  const Eigen::Vector2d start = rounded(Eigen::Vector2d(at + range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing))));
  const auto region = [&](const Eigen::Vector2d& p) { return g.space.region(g.space.grid().cell_at(p)); };
  if (!g.space.passable(start) || region(start) != region(region_of) || world::cast_ray_closest(g.statics, at, start) ||
      distance_to_path(start, path.waypoints_m) < config.b_path_gap_m) {
    return std::nullopt;
  }
  return start;
}

/// A start seen from a random point of `path` (the first 80 % of it), as start_seen_from.
std::optional<Eigen::Vector2d> start_in_view(const Generation& g, const world::Path& path, const Eigen::Vector2d& region_of, Rng& rng) {
  const auto [at, heading] = along(path.waypoints_m, rng.uniform(0.0, 0.8 * path.length_m));
  return start_seen_from(g, at, heading, path, region_of, rng);
}

using Reject = std::function<void(const char* why)>;

/// A's start, drawn in the free space (inside GeneratorConfig::start_box when it has one).
std::optional<Eigen::Vector2d> first_start(const Generation& g, Rng& rng, const Reject& reject) {
  const Eigen::Vector2d start = rounded(world::sample_passable(g.space, [&] { return rng.uniform01(); }));
  if (const auto& box = g.config.start_box;
      box && (start.x() < (*box)[0] || start.y() < (*box)[1] || start.x() > (*box)[2] || start.y() > (*box)[3])) {
    reject("A's start outside --start-box");
    return std::nullopt;
  }
  return start;
}

/// Heading along the first segment of a path.
double heading_along(const world::Path& path) {
  const auto& p = path.waypoints_m;
  return rounded(std::atan2(p[1].y() - p[0].y(), p[1].x() - p[0].x()), 1e-4);
}

/// The candidate's name, map, seed and a duration for its longest tour.
scenarios::Scenario scenario_frame(const Generation& g, const std::string& name, int index, double longest_tour_m) {
  scenarios::Scenario s;
  s.name = name;
  s.group = g.config.group;
  s.environment = g.config.environment;
  s.map_path = g.map_path;
  s.seed = Rng::stream(g.config.seed, "scenario seed", static_cast<std::uint64_t>(index))() >> 32;
  s.duration_s = std::ceil(1.5 * longest_tour_m / scenarios::RobotSpec{}.drive.cruise_speed_mps + 20.0);
  return s;
}

/// Robot A of a pair: its start and its tour of GeneratorConfig::goals legs.
struct ObserverTour {
  Eigen::Vector2d start;
  world::Path tour;
  std::vector<Eigen::Vector2d> goals;
};
std::optional<ObserverTour> observer_with_tour(const Generation& g, Rng& rng, const Reject& reject) {
  const auto start = first_start(g, rng, reject);
  if (!start) return std::nullopt;
  std::vector<Eigen::Vector2d> goals;
  auto tour = random_tour(g.space, *start, g.config.min_path_m, g.config.goals, rng, goals);
  if (!tour) {
    reject("no tour for A");
    return std::nullopt;
  }
  return ObserverTour{*start, std::move(*tour), std::move(goals)};
}

/// The paper's pair: A as given, B at `b_start` with a random heading, its camera off (as in the
/// paper, only A observes), delocalized at its first detection.
scenarios::Scenario pair_scenario(const Generation& g, const std::string& name, int index, double longest_tour_m, scenarios::RobotSpec a,
                                  const Eigen::Vector2d& b_start, std::vector<Eigen::Vector2d> b_goals, Rng& rng) {
  scenarios::Scenario s = scenario_frame(g, name, index, longest_tour_m);
  a.name = "A";
  scenarios::RobotSpec b;
  b.name = "B";
  b.start = {b_start.x(), b_start.y(), rounded(rng.uniform(-M_PI, M_PI), 1e-4)};
  b.goals = std::move(b_goals);
  b.filter_init = scenarios::FilterInit::kDelocalized;
  b.camera_enabled = false;
  s.robots = {std::move(a), std::move(b)};
  return s;
}

/// Whether the simulated run has A detect B at least min_detections times and both arrive.
bool detects_and_arrives(const SimWorld& world, const GeneratorConfig& config, const Reject& reject) {
  Simulation sim(world, world.scenario().seed);
  DetectionCounter counter;
  sim.run(counter);
  if (counter.count(0, 1) < config.min_detections || !sim.follower(0).done() || !sim.follower(1).done()) {
    reject("too few detections, or a robot not arriving");
    return false;
  }
  return true;
}

/// The paper's pair: A observes, B (camera off) is delocalized at A's first detection of it.
std::optional<scenarios::Scenario> pair_candidate(const Generation& g, const std::string& name, int index, Rng& rng, const Reject& reject) {
  const GeneratorConfig& config = g.config;
  const auto observer = observer_with_tour(g, rng, reject);
  if (!observer) return std::nullopt;
  const auto& [a_start, a_leg, a_goals] = *observer;
  std::vector<Eigen::Vector2d> b_goals;
  // Robot B: seen from a random point of A's path, inside A's field of view and range.
  const auto b_start = start_in_view(g, a_leg, a_start, rng);
  if (!b_start) {
    reject("no place for B in A's view");  // not free, another region, behind a wall or on A's path
    return std::nullopt;
  }
  const auto b_leg = random_tour(g.space, *b_start, config.b_min_path_m, config.goals, rng, b_goals);
  if (!b_leg) {
    reject("no tour for B");
    return std::nullopt;
  }

  scenarios::RobotSpec a;
  a.start = {a_start.x(), a_start.y(), heading_along(a_leg)};
  a.goals = a_goals;
  a.filter_init = config.observer_filter;
  scenarios::Scenario s = pair_scenario(g, name, index, std::max(a_leg.length_m, b_leg->length_m), a, *b_start, b_goals, rng);
  const SimWorld world(s, g.map);
  if (!detects_and_arrives(world, config, reject)) return std::nullopt;
  if (g.filter_map) {
    const auto seen = observer_at_first_detection(world, *g.filter_map);
    if (!seen || seen->shape.modes < config.min_modes || seen->weight_near_truth < 0.05) {
      reject("A's belief not multimodal at its first detection");
      return std::nullopt;
    }
  }
  return s;
}

constexpr int kPlacementDraws = 50;

/// The decoys of a minority observer at `truth` (MinorityObserver::layout), each with a random
/// heading; nothing when the draws find no such places.
std::optional<std::vector<Pose2>> place_decoys(const Generation& g, const MinorityObserver& m, const Pose2& truth, Rng& rng) {
  std::vector<Pose2> decoys;
  const auto far_enough = [&](const Eigen::Vector2d& p, std::size_t twin_of) {
    if ((p - truth.translation()).norm() < kDecoySeparationM) return false;
    for (std::size_t k = 0; k < decoys.size(); ++k) {
      if (k != twin_of && (p - decoys[k].translation()).norm() < kDecoySeparationM) return false;
    }
    return g.space.passable(p);
  };
  const auto heading = [&] { return rounded(rng.uniform(-M_PI, M_PI), 1e-4); };
  const double phase = rng.uniform(-M_PI, M_PI);
  for (int k = 0; k < m.decoys; ++k) {
    std::optional<Pose2> placed;
    for (int draw = 0; draw < kPlacementDraws && !placed; ++draw) {
      Eigen::Vector2d p;
      std::size_t twin_of = decoys.size();
      if (m.layout == DecoyLayout::kRing) {
        const double a = phase + 2.0 * M_PI * k / m.decoys, radius = kDecoySeparationM + rng.uniform(0.0, 2.0);
        p = truth.translation() + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
      } else if (m.layout == DecoyLayout::kTwins && k % 2 == 1) {
        const double a = rng.uniform(-M_PI, M_PI);
        twin_of = decoys.size() - 1;
        p = decoys.back().translation() + kTwinGapM * Eigen::Vector2d(std::cos(a), std::sin(a));
      } else {
        p = world::sample_passable(g.space, [&] { return rng.uniform01(); });
      }
      p = rounded(p);
      if (far_enough(p, twin_of)) placed = Pose2{p.x(), p.y(), twin_of < decoys.size() ? decoys[twin_of].theta : heading()};
    }
    if (!placed) return std::nullopt;
    decoys.push_back(*placed);
  }
  return decoys;
}

/// The paper's pair with a minority observer (GeneratorConfig::minority): A sees B from its start,
/// before its first correction; A's prior is its true pose at the weight given and the decoys.
std::optional<scenarios::Scenario> minority_candidate(const Generation& g, const std::string& name, int index, Rng& rng,
                                                      const Reject& reject) {
  const GeneratorConfig& config = g.config;
  const MinorityObserver& m = *config.minority;
  const auto observer = observer_with_tour(g, rng, reject);
  if (!observer) return std::nullopt;
  const auto& [a_start, a_leg, a_goals] = *observer;
  std::vector<Eigen::Vector2d> b_goals;
  const Pose2 a_pose{a_start.x(), a_start.y(), heading_along(a_leg)};
  const auto b_start = start_seen_from(g, a_start, a_pose.theta, a_leg, a_start, rng);
  if (!b_start) {
    reject("no place for B in A's view from its start");
    return std::nullopt;
  }
  const auto b_leg = random_tour(g.space, *b_start, config.b_min_path_m, config.goals, rng, b_goals);
  if (!b_leg) {
    reject("no tour for B");
    return std::nullopt;
  }
  const auto decoys = place_decoys(g, m, a_pose, rng);
  if (!decoys) {
    reject("no place for the decoys");
    return std::nullopt;
  }
  // Each decoy puts B where A's detection seen from it points: free and away from B, so that B's
  // own LiDAR can tell the places apart.
  const Eigen::Vector2d offset = *b_start - a_start;
  const double range = offset.norm(), bearing = std::atan2(offset.y(), offset.x()) - a_pose.theta;
  for (const Pose2& d : *decoys) {
    const Eigen::Vector2d implied = d.translation() + range * Eigen::Vector2d(std::cos(d.theta + bearing), std::sin(d.theta + bearing));
    if (!g.space.passable(implied) || (implied - *b_start).norm() < kDecoyImpliedGapM) {
      reject("a decoy putting B in a wall or near B");
      return std::nullopt;
    }
  }

  scenarios::RobotSpec a;
  a.start = a_pose;
  a.goals = a_goals;
  a.filter_init = scenarios::FilterInit::kHypotheses;
  a.prior.push_back({a_pose, m.true_mode_weight});
  for (const Pose2& d : *decoys) a.prior.push_back({d, (1.0 - m.true_mode_weight) / m.decoys});
  scenarios::Scenario s = pair_scenario(g, name, index, std::max(a_leg.length_m, b_leg->length_m), a, *b_start, b_goals, rng);
  const SimWorld world(s, g.map);
  if (!detects_and_arrives(world, config, reject)) return std::nullopt;
  const auto seen = observer_at_first_detection(world, *g.filter_map);
  if (!seen || std::abs(seen->weight_near_truth - m.true_mode_weight) > kMinorityTolerance * m.true_mode_weight + 0.01) {
    reject("A's true mode not at the weight given when it first sees B");
    return std::nullopt;
  }
  return s;
}

/// A team (GeneratorConfig::robots): A as in the pair; every further robot starts in the view of a
/// robot placed before it, drawn at random, and drives its own tour. Every camera is on, every
/// robot keeps right, the last `delocalized` robots are delocalized at their first detection.
std::optional<scenarios::Scenario> team_candidate(const Generation& g, const std::string& name, int index, Rng& rng, const Reject& reject) {
  const GeneratorConfig& config = g.config;
  const auto n = static_cast<std::size_t>(config.robots);
  const auto first = first_start(g, rng, reject);
  if (!first) return std::nullopt;
  std::vector<Eigen::Vector2d> starts{*first};
  std::vector<world::Path> tours;
  std::vector<std::vector<Eigen::Vector2d>> goals(n);
  for (std::size_t k = 0; k < n; ++k) {
    // A start in the view of a robot placed before it, away from every start so far; the draws
    // are repeated a few times before the candidate is given up.
    for (int draw = 0; k > 0 && starts.size() == k; ++draw) {
      if (draw == kPlacementDraws) {
        reject("no place for a robot in another's view, away from the others");
        return std::nullopt;
      }
      const auto seen_by = std::min(static_cast<std::size_t>(rng.uniform01() * static_cast<double>(k)), k - 1);
      const auto start = start_in_view(g, tours[seen_by], starts[0], rng);
      const auto too_close = [&](const Eigen::Vector2d& p) { return (p - *start).norm() < kStartSpacingM; };
      if (start && std::none_of(starts.begin(), starts.end(), too_close)) starts.push_back(*start);
    }
    auto tour = random_tour(g.space, starts[k], k == 0 ? config.min_path_m : config.b_min_path_m, config.goals, rng, goals[k]);
    if (!tour) {
      reject("no tour for a robot");
      return std::nullopt;
    }
    tours.push_back(std::move(*tour));
  }

  double longest = 0.0;
  for (const auto& tour : tours) longest = std::max(longest, tour.length_m);
  scenarios::Scenario s = scenario_frame(g, name, index, longest);
  const std::size_t tracking = n - static_cast<std::size_t>(config.delocalized);
  for (std::size_t k = 0; k < n; ++k) {
    scenarios::RobotSpec r;
    r.name = std::string(1, static_cast<char>('A' + k));
    r.start = {starts[k].x(), starts[k].y(), heading_along(tours[k])};
    r.goals = goals[k];
    r.filter_init = k < tracking ? config.observer_filter : scenarios::FilterInit::kDelocalized;
    r.drive.pass_offset_m = kTeamPassOffsetM;
    s.robots.push_back(std::move(r));
  }

  // Keep it only if every robot arrives, every delocalized robot is seen often enough, and enough
  // pairs see each other.
  const SimWorld world(s, g.map);
  Simulation sim(world, s.seed);
  DetectionCounter counter;
  sim.run(counter);
  for (std::size_t k = 0; k < n; ++k) {
    if (!sim.follower(static_cast<int>(k)).done()) {
      reject("a robot not arriving");
      return std::nullopt;
    }
  }
  for (std::size_t k = tracking; k < n; ++k) {
    int seen = 0;
    for (std::size_t j = 0; j < n; ++j) seen += counter.count(static_cast<int>(j), static_cast<int>(k));
    if (seen < config.min_detections) {
      reject("a delocalized robot seen too rarely");
      return std::nullopt;
    }
  }
  const auto pairs =
      std::count_if(counter.counts.begin(), counter.counts.end(), [&](const auto& pair) { return pair.second >= config.min_detections; });
  if (pairs < config.min_pairs) {
    reject("too few pairs seeing each other");
    return std::nullopt;
  }
  return s;
}

}  // namespace

std::vector<scenarios::Scenario> generate_scenarios(const GeneratorConfig& config, const std::function<void(int, int)>& progress) {
  if (config.robots != 0 && (config.robots < 2 || config.robots > kMaxTeamRobots)) {
    throw std::invalid_argument("generate_scenarios: robots must be 0 or in [2, 16]");
  }
  if (config.robots != 0 && (config.delocalized < 1 || config.delocalized >= config.robots)) {
    throw std::invalid_argument("generate_scenarios: delocalized must be in [1, robots - 1]");
  }
  const std::string map_path = world::resolve_map_path(config.environment);
  auto map = std::make_shared<const world::Map>(world::load_map(map_path));
  const world::Traversability space(map->grid, scenarios::RobotSpec{}.drive.clearance_m);
  if (space.passable_cells().empty()) throw std::runtime_error(map_path + ": no free space with the robots' clearance");
  std::optional<localization::LocalizationMap> filter_map;
  if (config.min_modes > 0 || config.minority) filter_map.emplace(make_localization_map(map->grid));
  b2World statics(b2Vec2(0, 0));
  world::add_static_geometry(statics, *map);
  const Generation g{config, map_path, map, space, statics, filter_map ? &*filter_map : nullptr};
  const std::string prefix =
      scenarios::to_name(config.name_prefix.empty() ? std::filesystem::path(map_path).stem().string() : config.name_prefix);

  std::vector<scenarios::Scenario> out;
  for (int index = 0; index < config.count; ++index) {
    Rng rng = Rng::stream(config.seed, "generator", static_cast<std::uint64_t>(index));
    const std::string name = prefix + "_" + (index < 10 ? "0" : "") + std::to_string(index);
    // Why candidates were turned down, for the message when none is kept.
    std::map<std::string, int> rejected;
    const Reject reject = [&](const char* why) { ++rejected[why]; };
    std::optional<scenarios::Scenario> kept;
    for (int attempt = 0; attempt < config.max_attempts && !kept; ++attempt) {
      kept = config.robots > 0 ? team_candidate(g, name, index, rng, reject)
             : config.minority ? minority_candidate(g, name, index, rng, reject)
                               : pair_candidate(g, name, index, rng, reject);
    }
    if (!kept) {
      std::string why;
      for (const auto& [reason, count] : rejected) why += (why.empty() ? "" : ", ") + reason + ": " + std::to_string(count);
      throw std::runtime_error("no scenario found in " + std::to_string(config.max_attempts) + " candidates on " + map_path +
                               " (turned down: " + why + ")");
    }
    kept->exchange.max_messages = config.max_messages;
    if (config.duration_s > 0.0) kept->duration_s = config.duration_s;
    out.push_back(std::move(*kept));
    if (progress) progress(index + 1, config.count);
  }
  return out;
}

}  // namespace cmcl::sim
