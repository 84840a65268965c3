#pragma once
/// The fixed-step simulation loop: immutable `SimWorld` (map, planner spaces) and mutable
/// `Simulation` (Box2D world, robots, sensors, random streams).

#include "cmcl/robots/odometry.hpp"
#include "cmcl/robots/path_follower.hpp"
#include "cmcl/robots/robot_body.hpp"
#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/sim/events.hpp"
#include "cmcl/sim/walker_route.hpp"
#include "cmcl/world/box2d_geometry.hpp"
#include "cmcl/world/map.hpp"
#include "cmcl/world/planner.hpp"

#include <box2d/box2d.h>

#include <map>
#include <optional>
#include <span>
#include <memory>

namespace cmcl::sim {

/// What does not change during a run: the scenario, its map and the planner's spaces.
class SimWorld {
 public:
  explicit SimWorld(scenarios::Scenario scenario);
  /// Shares an already loaded map (e.g. across the candidates of the generator).
  SimWorld(scenarios::Scenario scenario, std::shared_ptr<const world::Map> map);

  const scenarios::Scenario& scenario() const { return scenario_; }
  const world::Map& map() const { return *map_; }
  std::shared_ptr<const world::Map> shared_map() const { return map_; }
  /// The grid inflated by `clearance_m` (computed once per clearance).
  const world::Traversability& space(double clearance_m) const;
  double dt_s() const { return 1.0 / scenario_.steps_per_second; }
  /// Each robot's planned path through its goals (A* on the grid inflated by its clearance).
  std::vector<std::vector<Eigen::Vector2d>> planned_paths() const;
  /// What the simulator builds beyond the map: the scenario's objects, then its clutter boxes
  /// (placed from the stream "world/clutter" of the scenario seed), counter-clockwise polygons.
  const std::vector<std::vector<Eigen::Vector2d>>& unmapped_objects() const { return unmapped_; }
  /// The map's shapes as built: without the parts inside the scenario's removed polygons, each
  /// moved by its construction error (stream "world/walls" of the scenario seed); nothing when
  /// the map is built as drawn.
  const std::optional<world::VectorWorld>& built_walls() const { return built_; }
  /// The scenario's walkers' loops, in its order.
  const std::vector<WalkerRoute>& walker_routes() const { return walker_routes_; }
  /// One step of every walker: arc lengths `s_m` (one per walker) advanced by WalkerRoute::advance
  /// from the robots' positions at the start of the step; the simulator and the pictures both call it.
  void advance_walkers(std::vector<double>& s_m, std::span<const Eigen::Vector2d> robots_m) const;

 private:
  void place_clutter();
  void build_walls();

  scenarios::Scenario scenario_;
  std::shared_ptr<const world::Map> map_;
  std::vector<std::vector<Eigen::Vector2d>> unmapped_;
  std::optional<world::VectorWorld> built_;
  std::vector<WalkerRoute> walker_routes_;
  mutable std::map<double, std::unique_ptr<world::Traversability>> spaces_;
};

/// Refuse up front what a run of `scenario` would not finish within the project's limits
/// (docs/reliability.md, "Limits"): a simulated run whose event log could exceed
/// kMaxEventLogBytes; filters of `particles` each, more than kMaxParticlesInAllFilters over the
/// robots. Each throws cmcl::InputError naming the scenario file, the key and the estimate.
void check_event_log_size(const scenarios::Scenario& scenario);
void check_particles(const scenarios::Scenario& scenario, int particles);

/// Both checks at the scenario's own particle count, then its world and physics built as a run
/// builds them (clutter, walls, bodies, ray caster): what `cmcl scenario check` and the scenario
/// fuzz target ask of a scenario. Throws cmcl::InputError.
void check_runnable(const scenarios::Scenario& scenario);

/// One run's mutable state. Random streams: "<robot>/lidar", "<robot>/camera",
/// "<robot>/odometry", derived from the scenario seed (or the override).
class Simulation {
 public:
  Simulation(const SimWorld& world, std::uint64_t seed);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Emits the events of step 0 (the initial state).
  void start(EventSink& sink);
  /// Advances one physics step and emits its events. False once the run is over.
  bool step(EventSink& sink);
  /// start(), then step() until the end.
  void run(EventSink& sink);

  std::int64_t current_step() const { return step_; }
  double time_s() const { return step_time_s(step_, world_.scenario().steps_per_second); }
  bool finished() const;
  std::size_t robot_count() const { return robots_.size(); }
  Pose2 true_pose(int robot) const { return robots_[static_cast<std::size_t>(robot)].body.pose(); }
  const robots::PathFollower& follower(int robot) const { return robots_[static_cast<std::size_t>(robot)].follower; }
  const b2World& physics() const { return *physics_; }
  /// Where walker `i` is now, as the physics has it.
  Eigen::Vector2d walker_position(std::size_t i) const;

 private:
  struct RobotState {
    robots::RobotBody body;
    robots::PathFollower follower;
    robots::Odometry odometry;
    Rng lidar_rng;
    Rng lidar_faults_rng;
    Rng camera_rng;
    Rng camera_faults_rng;
    const scenarios::RobotSpec* spec;
    robots::CameraConfig camera;  ///< as simulated: the spec's, with the original's noise where the scenario asks (docs/original.md)
  };
  void emit(EventSink& sink);

  const SimWorld& world_;
  std::unique_ptr<b2World> physics_;
  std::unique_ptr<world::RayCaster> rays_;  ///< the LiDARs and cameras cast through it
  std::vector<RobotState> robots_;
  std::vector<b2Body*> walkers_;    ///< kinematic discs, driven along SimWorld::walker_routes
  std::vector<double> walker_s_m_;  ///< each walker's arc length along its loop
  std::int64_t step_ = 0;
  std::int64_t last_step_ = 0;
};

}  // namespace cmcl::sim
