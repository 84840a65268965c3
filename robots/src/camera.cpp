#include "cmcl/robots/camera.hpp"

#include "cmcl/world/box2d_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace cmcl::robots {

RangeBearing relative_range_bearing(const Pose2& map_T_observer, const Pose2& map_T_target) {
  const Eigen::Vector2d p = map_T_observer.inverse().transform(map_T_target.translation());
  return {p.norm(), std::atan2(p.y(), p.x())};
}

bool can_see(const world::RayCaster& rays, const b2Body* observer, const b2Body* target, const Pose2& map_T_observer,
             const Pose2& map_T_target, const CameraConfig& config) {
  const RangeBearing rb = relative_range_bearing(map_T_observer, map_T_target);
  if (rb.range_m > config.range_max_m || std::abs(rb.bearing_rad) > 0.5 * config.fov_rad) return false;
  const auto hit = rays.closest(map_T_observer.translation(), map_T_target.translation(), observer);
  return hit && hit->fixture->GetBody() == target;
}

std::optional<RangeBearing> detect(const world::RayCaster& rays, const b2Body* observer, const b2Body* target, const Pose2& map_T_observer,
                                   const Pose2& map_T_target, const CameraConfig& config, Rng& rng) {
  if (!can_see(rays, observer, target, map_T_observer, map_T_target, config)) return std::nullopt;
  const RangeBearing truth = relative_range_bearing(map_T_observer, map_T_target);
  const double error = config.noise.sigma_range_rel * truth.range_m * rng.normal();
  const double range = truth.range_m + (config.half_normal_range ? std::abs(error) : error);
  const double bearing = wrap_angle(truth.bearing_rad + config.noise.sigma_bearing_rad * rng.normal());
  return RangeBearing{std::max(range, 0.0), bearing};
}

bool detection_kept(const CameraConfig& config, Rng& faults) {
  return config.faults.miss_probability <= 0.0 || faults.uniform01() >= config.faults.miss_probability;
}

std::optional<FalseDetection> false_detection(const CameraConfig& config, int observer, int robots, Rng& faults) {
  if (config.faults.false_detection_rate_hz <= 0.0 || robots < 2) return std::nullopt;
  if (faults.uniform01() >= config.faults.false_detection_rate_hz / config.rate_hz) return std::nullopt;
  // One of the robots-1 others: index k among them, skipping the observer.
  const int k = std::min(robots - 2, static_cast<int>(faults.uniform01() * (robots - 1)));
  const int target = k < observer ? k : k + 1;
  const double range = config.range_max_m * faults.uniform01();
  const double bearing = config.fov_rad * (faults.uniform01() - 0.5);
  return FalseDetection{target, {range, bearing}};
}

}  // namespace cmcl::robots
