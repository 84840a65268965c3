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

bool in_sector(const AngleSector& sector, double angle_rad) {
  const double turn = 2.0 * std::numbers::pi;
  const auto ccw_from = [&](double deg) {
    const double a = std::fmod(angle_rad - deg * std::numbers::pi / 180.0, turn);
    return a < 0.0 ? a + turn : a;
  };
  const double width = std::fmod(sector.to_deg - sector.from_deg + 360.0, 360.0) * std::numbers::pi / 180.0;
  return ccw_from(sector.from_deg) < (width == 0.0 ? turn : width);
}

BeamReading with_faults(const LidarFaults& faults, BeamReading ideal, std::optional<double> true_range_m, double range_max_m, Rng& rng) {
  if (!faults.any_beam_fault()) return ideal;
  // One draw picks at most one fault: the probabilities' running sums are its thresholds.
  const double u = rng.uniform01();
  double threshold = faults.dropout_probability;
  if (u < threshold) return {range_max_m, false};
  threshold += faults.max_range_probability;
  if (u < threshold) return {range_max_m, true};
  threshold += faults.short_return_probability;
  if (u < threshold) return {true_range_m.value_or(range_max_m) * rng.uniform01(), true};
  return ideal;
}

Scan simulate_scan(const world::RayCaster& rays, const b2Body* own_body, const Pose2& map_T_robot, const LidarConfig& config, Rng& rng,
                   Rng& faults) {
  Scan scan = empty_scan(config);
  const Eigen::Vector2d origin = map_T_robot.translation();
  const auto& blocked = config.faults.blocked_sectors;
  for (int i = 0; i < config.beams; ++i) {
    const auto blocks = [&](const AngleSector& s) { return in_sector(s, scan.angle_min_rad + i * scan.angle_increment_rad); };
    if (std::any_of(blocked.begin(), blocked.end(), blocks)) continue;
    const double angle = map_T_robot.theta + scan.angle_min_rad + i * scan.angle_increment_rad;
    const Eigen::Vector2d end = origin + config.range_max_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const auto hit = rays.closest(origin, end, own_body);
    // The ideal reading: the closest hit with its noise, or max range without a return.
    BeamReading reading{config.range_max_m, hit.has_value()};
    if (hit)
      reading.range_m =
          std::clamp(hit->distance_m + (config.noise_m + config.noise_rel * hit->distance_m) * rng.normal(), 0.0, config.range_max_m);
    reading = with_faults(config.faults, reading, hit ? std::optional(hit->distance_m) : std::nullopt, config.range_max_m, faults);
    scan.ranges_m[static_cast<std::size_t>(i)] = static_cast<float>(reading.range_m);
    scan.hit[static_cast<std::size_t>(i)] = reading.returned ? 1 : 0;
  }
  return scan;
}

}  // namespace cmcl::robots
