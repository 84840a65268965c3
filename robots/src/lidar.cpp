#include "cmcl/robots/lidar.hpp"

#include "cmcl/world/box2d_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cmcl::robots {

Scan empty_scan(const LidarConfig& config) {
  Scan scan;
  const bool full_circle = config.fov_rad >= 2.0 * std::numbers::pi - 1e-9;
  scan.angle_min_rad = -0.5 * config.fov_rad;
  scan.angle_increment_rad = full_circle || config.beams < 2 ? config.fov_rad / config.beams : config.fov_rad / (config.beams - 1);
  scan.range_max_m = config.range_max_m;
  scan.ranges_m.assign(static_cast<std::size_t>(config.beams), static_cast<float>(config.range_max_m));
  scan.hit.assign(static_cast<std::size_t>(config.beams), 0);
  return scan;
}

Scan simulate_scan(const b2World& world, const b2Body* own_body, const localization::Pose2& map_T_robot, const LidarConfig& config,
                   localization::Rng& rng) {
  Scan scan = empty_scan(config);
  const Eigen::Vector2d origin = map_T_robot.translation();
  for (int i = 0; i < config.beams; ++i) {
    const double angle = map_T_robot.theta + scan.angle_min_rad + i * scan.angle_increment_rad;
    const Eigen::Vector2d end = origin + config.range_max_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const auto hit = world::cast_ray_closest(world, origin, end, own_body);
    if (!hit) continue;
    const double noisy = hit->distance_m + config.noise_m * rng.normal();
    scan.ranges_m[static_cast<std::size_t>(i)] = static_cast<float>(std::clamp(noisy, 0.0, config.range_max_m));
    scan.hit[static_cast<std::size_t>(i)] = 1;
  }
  return scan;
}

}  // namespace cmcl::robots
