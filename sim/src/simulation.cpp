#include "cmcl/sim/simulation.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/event_log.hpp"
#include "cmcl/robots/path_follower.hpp"
#include "cmcl/world/box2d_geometry.hpp"
#include "cmcl/world/geometry.hpp"
#include "cmcl/world/planner.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>

namespace cmcl::sim {

namespace {

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", bytes / 1e9);
  return text;
}

}  // namespace

void check_event_log_size(const scenarios::Scenario& scenario) {
  if (const double bytes = event_log_bytes(scenario); bytes > static_cast<double>(kMaxEventLogBytes)) {
    throw InputError(scenario.file, "duration_s",
                     "the event log of this run would take up to " + gigabytes(bytes) +
                         " GB, above the 4.3 GB (4 GiB) an event log may hold: shorten duration_s, or use fewer robots, beams or "
                         "lidar.rate_hz");
  }
}

void check_particles(const scenarios::Scenario& scenario, int particles) {
  if (const std::string problem = scenarios::particles_problem(particles, scenario.robots.size()); !problem.empty()) {
    throw InputError(scenario.file, "particles", problem);
  }
}

void check_runnable(const scenarios::Scenario& scenario) {
  check_event_log_size(scenario);
  check_particles(scenario, scenarios::particle_count(scenario));
  const SimWorld world(scenario);
  const Simulation simulation(world, scenario.seed);
}

SimWorld::SimWorld(scenarios::Scenario scenario)
    : SimWorld(scenario, std::make_shared<const world::Map>(world::load_map(scenario.map_path))) {}

SimWorld::SimWorld(scenarios::Scenario scenario, std::shared_ptr<const world::Map> map)
    : scenario_(std::move(scenario)), map_(std::move(map)), unmapped_(scenario_.world.objects) {
  place_clutter();
  build_walls();
  for (const auto& walker : scenario_.world.walkers) walker_routes_.emplace_back(walker);
}

namespace {

/// The pieces of `shape` left when the parts inside `removed` are not built: a wall loses the
/// parts of its segments inside any polygon (what is left of each segment becomes a wall of its
/// own, ending half its thickness before the polygon); a polygon or a circle, outline included,
/// is left out whole when its centre is inside one.
std::vector<world::Shape> pieces_outside(const world::Shape& shape, const std::vector<std::vector<Eigen::Vector2d>>& removed) {
  if (removed.empty()) return {shape};
  if (shape.type != world::Shape::Type::kWall) {
    Eigen::Vector2d centre = shape.center_m;
    if (shape.type == world::Shape::Type::kPolygon) {
      centre.setZero();
      for (const auto& p : shape.points) centre += p / static_cast<double>(shape.points.size());
    }
    const bool gone =
        std::any_of(removed.begin(), removed.end(), [&](const auto& polygon) { return world::inside_polygon(centre, polygon); });
    return gone ? std::vector<world::Shape>{} : std::vector<world::Shape>{shape};
  }
  std::vector<world::Shape> out;
  bool cut_any = false;
  const std::size_t n = shape.points.size(), segments = shape.closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d a = shape.points[k], b = shape.points[(k + 1) % n];
    // Each cut widened by half the wall's thickness, so the round end of a remaining piece stops
    // at the polygon's edge.
    const double widen = 0.5 * shape.band_m / std::max((b - a).norm(), 1e-12);
    std::vector<std::pair<double, double>> cuts;
    for (const auto& polygon : removed) {
      if (const auto cut = world::clip_to_convex(a, b, polygon)) cuts.emplace_back(cut->first - widen, cut->second + widen);
    }
    std::sort(cuts.begin(), cuts.end());
    cut_any = cut_any || !cuts.empty();
    double from = 0.0;
    const auto keep = [&](double t0, double t1) {
      if ((t1 - t0) * (b - a).norm() < 1e-6) return;
      world::Shape piece = shape;
      piece.points = {a + t0 * (b - a), a + t1 * (b - a)};
      piece.closed = false;
      out.push_back(std::move(piece));
    };
    for (const auto& [t0, t1] : cuts) {
      if (t0 > from) keep(from, t0);
      from = std::max(from, t1);
    }
    if (from < 1.0) keep(from, 1.0);
  }
  return cut_any ? out : std::vector<world::Shape>{shape};  // a wall not cut stays as drawn
}

}  // namespace

void SimWorld::build_walls() {
  const double sigma = scenario_.world.wall_offset_sigma_m;
  if ((sigma == 0.0 && scenario_.world.removed.empty()) || !map_->vector) return;
  built_ = *map_->vector;
  built_->shapes.clear();
  Rng rng = Rng::stream(scenario_.seed, "world/walls");
  for (const world::Shape& shape : map_->vector->shapes) {
    // One offset per drawn shape, shared by its pieces.
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
    if (sigma > 0.0) {
      const double dx = sigma * rng.normal();
      offset = {dx, sigma * rng.normal()};
    }
    for (world::Shape& piece : pieces_outside(shape, scenario_.world.removed)) {
      for (Eigen::Vector2d& p : piece.points) p += offset;
      piece.center_m += offset;
      built_->shapes.push_back(std::move(piece));
    }
  }
}

void SimWorld::place_clutter() {
  const scenarios::ClutterSpec& clutter = scenario_.world.clutter;
  if (clutter.count == 0) return;
  // Every robot's way: its start, then its planned path through its goals ...
  std::vector<std::vector<Eigen::Vector2d>> ways = planned_paths();
  for (std::size_t i = 0; i < ways.size(); ++i) ways[i].insert(ways[i].begin(), scenario_.robots[i].start.translation());
  // ... and every walker's loop, with its radius added to the clearance below.
  std::vector<double> margins(ways.size(), 0.0);
  for (const auto& walker : scenario_.world.walkers) {
    ways.push_back(walker.path);
    ways.back().push_back(walker.path.front());
    margins.push_back(walker.radius_m);
  }
  // Centres in the free space inflated by the largest box's half diagonal, so every box fits.
  const world::Traversability& fits = space(clutter.size_max_m * std::sqrt(0.5));
  if (fits.passable_cells().empty()) {
    throw InputError(scenario_.file, "world.clutter.size_max_m",
                     "no free cell of the map is " + std::to_string(clutter.size_max_m * std::sqrt(0.5)) +
                         " m from every wall: no box of this size fits (lower size_max_m)");
  }
  Rng rng = Rng::stream(scenario_.seed, "world/clutter");
  std::vector<std::pair<Eigen::Vector2d, double>> placed;  // centre, half diagonal
  for (int attempt = 0; attempt < 200 * clutter.count && static_cast<int>(placed.size()) < clutter.count; ++attempt) {
    const double a = rng.uniform(clutter.size_min_m, clutter.size_max_m), b = rng.uniform(clutter.size_min_m, clutter.size_max_m);
    const double angle = rng.uniform(0.0, std::numbers::pi);
    const Eigen::Vector2d centre = world::sample_passable(fits, [&] { return rng.uniform01(); });
    const double r = 0.5 * std::hypot(a, b);
    bool clear_of_ways = true;
    for (std::size_t w = 0; w < ways.size() && clear_of_ways; ++w) {
      clear_of_ways = world::distance_to_polyline(centre, ways[w], false) >= r + clutter.clearance_m + margins[w];
    }
    const auto clear_of_box = [&](const auto& box) { return (centre - box.first).norm() >= r + box.second; };
    if (!clear_of_ways || !std::all_of(placed.begin(), placed.end(), clear_of_box)) continue;
    placed.emplace_back(centre, r);
    const Eigen::Rotation2Dd rotation(angle);
    std::vector<Eigen::Vector2d> box;
    for (const auto& corner : {Eigen::Vector2d(-a, -b), Eigen::Vector2d(a, -b), Eigen::Vector2d(a, b), Eigen::Vector2d(-a, b)}) {
      box.push_back(centre + rotation * (0.5 * corner));
    }
    unmapped_.push_back(std::move(box));
  }
  if (static_cast<int>(placed.size()) < clutter.count) {
    throw InputError(scenario_.file, "world.clutter.count",
                     "placed " + std::to_string(placed.size()) + " of " + std::to_string(clutter.count) +
                         " boxes: too little free space away from the robots' ways (lower count, size_max_m or clearance_m)");
  }
}

void SimWorld::advance_walkers(std::vector<double>& s_m, std::span<const Eigen::Vector2d> robots_m) const {
  for (std::size_t w = 0; w < walker_routes_.size(); ++w) s_m[w] = walker_routes_[w].advance(s_m[w], robots_m, dt_s());
}

std::vector<std::vector<Eigen::Vector2d>> SimWorld::planned_paths() const {
  std::vector<std::vector<Eigen::Vector2d>> paths;
  for (const auto& spec : scenario_.robots) {
    paths.push_back(robots::PathFollower(spec.drive, space(spec.drive.clearance_m), spec.start.translation(), spec.goals).path());
  }
  return paths;
}

const world::Traversability& SimWorld::space(double clearance_m) const {
  auto& slot = spaces_[clearance_m];
  if (!slot) slot = std::make_unique<world::Traversability>(map_->grid, clearance_m);
  return *slot;
}

Simulation::Simulation(const SimWorld& world, std::uint64_t seed) : world_(world), physics_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  if (world.built_walls()) {
    world::add_static_geometry(*physics_, *world.built_walls());
  } else {
    world::add_static_geometry(*physics_, world.map());
  }
  if (!world.unmapped_objects().empty()) world::add_solid_polygons(*physics_, world.unmapped_objects());
  rays_ = std::make_unique<world::RayCaster>(*physics_);  // the walls and objects, indexed once
  const auto& scenario = world.scenario();
  for (const auto& walker : scenario.world.walkers) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position.Set(static_cast<float>(walker.path.front().x()), static_cast<float>(walker.path.front().y()));
    b2Body* body = physics_->CreateBody(&def);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(walker.radius_m);
    body->CreateFixture(&disc, 1.0f);
    walkers_.push_back(body);
    walker_s_m_.push_back(0.0);
  }
  robots_.reserve(scenario.robots.size());
  for (const auto& spec : scenario.robots) {
    robots_.push_back(RobotState{
        robots::RobotBody(*physics_, spec.body, spec.start),
        robots::PathFollower(spec.drive, world.space(spec.drive.clearance_m), spec.start.translation(), spec.goals),
        robots::Odometry(spec.odometry, spec.start, Rng::stream(seed, spec.name + "/odometry")),
        Rng::stream(seed, spec.name + "/lidar"),
        Rng::stream(seed, spec.name + "/lidar/faults"),
        Rng::stream(seed, spec.name + "/camera"),
        Rng::stream(seed, spec.name + "/camera/faults"),
        &spec,
        spec.camera,
    });
    if (scenario.original.detections) {
      // The original's detection noise (docs/original.md, B6): positive range errors, sigma 0.05 r and 0.05 rad.
      robots::CameraConfig& camera = robots_.back().camera;
      camera.noise = {.sigma_range_rel = 0.05, .sigma_bearing_rad = 0.05};
      camera.half_normal_range = true;
    }
  }
  last_step_ = static_cast<std::int64_t>(std::llround(scenario.duration_s * scenario.steps_per_second));
}

Eigen::Vector2d Simulation::walker_position(std::size_t i) const {
  const b2Vec2 p = walkers_[i]->GetPosition();
  return {p.x, p.y};
}

bool Simulation::finished() const {
  if (step_ >= last_step_) return true;
  for (const auto& r : robots_) {
    if (!r.follower.done()) return false;
  }
  return true;
}

void Simulation::start(EventSink& sink) {
  step_ = 0;
  emit(sink);
}

bool Simulation::step(EventSink& sink) {
  if (finished()) return false;
  const double dt = world_.dt_s();
  std::vector<Eigen::Vector2d> positions;
  for (const auto& r : robots_) positions.push_back(r.body.pose().translation());
  // Each walker heads for where its loop has it at the end of the step (it waits for a robot in
  // front of it); robots yield to walkers as to each other.
  world_.advance_walkers(walker_s_m_, positions);
  std::vector<Eigen::Vector2d> walkers_m;
  for (std::size_t w = 0; w < walkers_.size(); ++w) {
    walkers_m.push_back(walker_position(w));
    const Eigen::Vector2d velocity = (world_.walker_routes()[w].at(walker_s_m_[w]) - walkers_m.back()) / dt;
    walkers_[w]->SetLinearVelocity(b2Vec2(static_cast<float>(velocity.x()), static_cast<float>(velocity.y())));
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    std::vector<Eigen::Vector2d> others;
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      if (j != i) others.push_back(positions[j]);
    }
    others.insert(others.end(), walkers_m.begin(), walkers_m.end());
    auto& r = robots_[i];
    r.body.apply(r.follower.update(r.body.pose(), others, dt), dt);
  }
  physics_->Step(static_cast<float>(dt), 8, 3);
  ++step_;
  emit(sink);
  return true;
}

void Simulation::run(EventSink& sink) {
  start(sink);
  while (step(sink)) {
  }
}

void Simulation::emit(EventSink& sink) {
  const int rate = world_.scenario().steps_per_second;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    auto& r = robots_[i];
    const auto pose = r.body.pose();
    const int index = static_cast<int>(i);
    sink.on_ground_truth(step_, index, pose);
    if (step_ > 0) r.odometry.update(pose);
    sink.on_odometry(step_, index, r.odometry.pose());
    if (step_ % (rate / r.spec->lidar.rate_hz) == 0) {
      sink.on_scan(step_, index, robots::simulate_scan(*rays_, r.body.body(), pose, r.spec->lidar, r.lidar_rng, r.lidar_faults_rng));
    }
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    auto& observer = robots_[i];
    const robots::CameraConfig& camera = observer.camera;
    if (!observer.spec->camera_enabled || step_ % (rate / camera.rate_hz) != 0) continue;
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      if (j == i) continue;
      const auto& target = robots_[j];
      const auto seen = robots::detect(*rays_, observer.body.body(), target.body.body(), observer.body.pose(), target.body.pose(), camera,
                                       observer.camera_rng);
      if (seen && robots::detection_kept(camera, observer.camera_faults_rng)) {
        sink.on_detection(step_, Detection{static_cast<int>(i), static_cast<int>(j), *seen});
      }
    }
    if (const auto phantom =
            robots::false_detection(camera, static_cast<int>(i), static_cast<int>(robots_.size()), observer.camera_faults_rng)) {
      sink.on_detection(step_, Detection{static_cast<int>(i), phantom->target, phantom->seen});
    }
  }
  sink.on_step_end(step_);
}

}  // namespace cmcl::sim
