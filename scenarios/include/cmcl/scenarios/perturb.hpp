#pragma once
/// Harder copies of scenarios: a named profile of world and sensor conditions applied to every
/// robot of a scenario (docs/scenario-format.md, "Perturbed copies"). The simulated world and the
/// sensors change; starts, goals, seeds and the filters stay.

#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/world/occupancy_grid.hpp"

#include <string>
#include <vector>

namespace cmcl::scenarios {

/// The conditions one profile sets.
struct PerturbProfile {
  std::string name;
  ClutterSpec clutter;               ///< its count is the most boxes; fewer where the free space holds fewer
  double wall_offset_sigma_m = 0.0;  ///< on cmcl-world maps only
  double lidar_noise_rel = 0.0;      ///< range-proportional noise, beside the faults
  robots::LidarFaults lidar_faults;
  robots::CameraFaults camera_faults;
  robots::OdometryFaults odometry_faults;
  int walkers = 0;    ///< people, each walking back and forth on a shortest path
  WalkerSpec walker;  ///< their radius and speed
};

/// The profiles by name: "realistic", "lab".
const std::vector<PerturbProfile>& perturb_profiles();

/// `scenario` with the profile's conditions; the clutter count as given (the caller lowers it
/// where the boxes do not fit). Each walker walks to and fro between two points of `grid` 4 to
/// 15 m apart by the shortest path at its radius plus 0.1 m (its turns to the centimetre), starting at least 1 m from every
/// robot's start; the points come from the stream "perturb/walkers" of the scenario seed.
Scenario perturbed(const Scenario& scenario, const PerturbProfile& profile, const world::OccupancyGrid& grid);

}  // namespace cmcl::scenarios
