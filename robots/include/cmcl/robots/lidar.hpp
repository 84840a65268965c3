#pragma once
/// 2-D LiDAR simulated by closest-hit Box2D ray casts.

#include "cmcl/core/pose.hpp"
#include "cmcl/core/random.hpp"
#include "cmcl/robots/sensors_config.hpp"
#include "cmcl/world/box2d_geometry.hpp"

#include <box2d/box2d.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace cmcl::robots {

/// One scan in the robot frame: beam i points at angle_min + i * angle_increment, counter-clockwise
/// from the robot's x axis. A beam with no hit reads `range_max_m` and has hit[i] = 0.
struct Scan {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_max_m = 12.0;
  std::vector<float> ranges_m;
  std::vector<std::uint8_t> hit;
};

/// Beam geometry of a configuration: a full circle spreads the beams without repeating the
/// first direction; a partial field of view spans it end to end, centred on the x axis.
Scan empty_scan(const LidarConfig& config);

/// One beam's reading: its range and whether it counts as a return.
struct BeamReading {
  double range_m = 0.0;
  bool returned = false;
};

/// The beam's `ideal` reading after its faults (LidarFaults): one draw from `rng` when any fault
/// has a probability above 0 (two for a short return, uniform in [0, the true range or, without
/// a hit, max range)); `ideal` itself otherwise.
BeamReading with_faults(const LidarFaults& faults, BeamReading ideal, std::optional<double> true_range_m, double range_max_m, Rng& rng);

/// Whether the direction `angle_rad` (robot frame, any value) lies in the sector.
bool in_sector(const AngleSector& sector, double angle_rad);

/// Casts every beam outside the blocked sectors from the robot's centre, ignoring `own_body`;
/// other robots are seen. Hits get Gaussian range noise (sigma noise_m + noise_rel * range,
/// clamped to [0, range_max]) from `rng`; the faults draw from `faults` only when one has a
/// probability above 0, so the noise of the other beams stays as without them.
Scan simulate_scan(const world::RayCaster& rays, const b2Body* own_body, const Pose2& map_T_robot, const LidarConfig& config, Rng& rng,
                   Rng& faults);

}  // namespace cmcl::robots
