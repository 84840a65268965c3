#include "cmcl/scenarios/perturb.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/core/random.hpp"
#include "cmcl/world/planner.hpp"

#include <algorithm>

namespace cmcl::scenarios {

const std::vector<PerturbProfile>& perturb_profiles() {
  static const std::vector<PerturbProfile> profiles = [] {
    // A lab as the paper's real runs met it (Sec. V-B, VI-A): things on the floor that no map has,
    // walls a couple of centimetres off the plan, people walking, a LiDAR that misses and returns
    // short, a camera that misses and now and then sees a robot that is not there, odometry a few
    // percent off.
    const PerturbProfile realistic{
        .name = "realistic",
        .clutter = {.count = 10, .size_min_m = 0.2, .size_max_m = 0.6, .clearance_m = 0.5},
        .wall_offset_sigma_m = 0.02,
        .lidar_noise_rel = 0.01,
        .lidar_faults = {.blocked_sectors = {},
                         .dropout_probability = 0.02,
                         .max_range_probability = 0.01,
                         .short_return_probability = 0.03},
        .camera_faults = {.miss_probability = 0.1, .false_detection_rate_hz = 0.05},
        .odometry_faults = {.scale_error = {0.02, -0.02, 0.03}},
        .walkers = 2,
        .walker = {.radius_m = 0.25, .speed_mps = 0.8, .path = {}},
    };
    // The paper's lab reconstruction of a room: the same sensors, the maze built a few
    // centimetres off its plan, a few things on the floor, nobody walking, and the robot's arm in
    // front of the LiDAR, leaving it 300 degrees.
    PerturbProfile lab = realistic;
    lab.name = "lab";
    lab.clutter = {.count = 4, .size_min_m = 0.2, .size_max_m = 0.4, .clearance_m = 0.4};
    lab.wall_offset_sigma_m = 0.03;
    lab.lidar_faults.blocked_sectors = {{330.0, 30.0}};
    lab.walkers = 0;
    return std::vector<PerturbProfile>{realistic, lab};
  }();
  return profiles;
}

namespace {

std::vector<WalkerSpec> place_walkers(const Scenario& scenario, const PerturbProfile& profile, const world::OccupancyGrid& grid) {
  std::vector<WalkerSpec> walkers;
  if (profile.walkers == 0) return walkers;
  const world::Traversability space(grid, profile.walker.radius_m + 0.1);
  Rng rng = Rng::stream(scenario.seed, "perturb/walkers");
  const auto uniform01 = [&] { return rng.uniform01(); };
  for (int attempt = 0; attempt < 200 * profile.walkers && static_cast<int>(walkers.size()) < profile.walkers; ++attempt) {
    const Eigen::Vector2d from = world::sample_passable(space, uniform01), to = world::sample_passable(space, uniform01);
    const bool clear_of_starts = std::all_of(scenario.robots.begin(), scenario.robots.end(),
                                             [&](const RobotSpec& r) { return (r.start.translation() - from).norm() >= 1.0; });
    const auto way = clear_of_starts ? world::plan_path(space, from, to) : std::nullopt;
    if (!way || way->length_m < 4.0 || way->length_m > 15.0) continue;
    WalkerSpec walker = profile.walker;
    walker.path = way->waypoints_m;  // there, then back through the same turns
    walker.path.insert(walker.path.end(), way->waypoints_m.rbegin() + 1, way->waypoints_m.rend() - 1);
    // To the centimetre, for a readable file; the 0.1 m margin keeps the loop clear of the walls.
    for (Eigen::Vector2d& p : walker.path) p = (100.0 * p).array().round() / 100.0;
    walkers.push_back(std::move(walker));
  }
  if (static_cast<int>(walkers.size()) < profile.walkers) {
    throw InputError(scenario.file, "world.walkers", "found no walk of 4 to 15 m for " + std::to_string(profile.walkers) + " walkers");
  }
  return walkers;
}

}  // namespace

Scenario perturbed(const Scenario& scenario, const PerturbProfile& profile, const world::OccupancyGrid& grid) {
  Scenario out = scenario;
  out.world.walkers = place_walkers(scenario, profile, grid);
  out.world.clutter = profile.clutter;
  out.world.wall_offset_sigma_m = profile.wall_offset_sigma_m;
  for (RobotSpec& robot : out.robots) {
    robot.lidar.noise_rel = profile.lidar_noise_rel;
    robot.lidar.faults = profile.lidar_faults;
    robot.camera.faults = profile.camera_faults;
    robot.odometry.faults = profile.odometry_faults;
  }
  return out;
}

}  // namespace cmcl::scenarios
