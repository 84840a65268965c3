#include "cmcl/robots/camera.hpp"

#include "cmcl/world/box2d_geometry.hpp"

#include <cmath>

namespace cmcl::robots {

RangeBearing relative_range_bearing(const localization::Pose2& map_T_observer, const localization::Pose2& map_T_target) {
  const Eigen::Vector2d p = map_T_observer.inverse().transform(map_T_target.translation());
  return {p.norm(), std::atan2(p.y(), p.x())};
}

bool can_see(const b2World& world, const b2Body* observer, const b2Body* target, const localization::Pose2& map_T_observer,
             const localization::Pose2& map_T_target, const CameraConfig& config) {
  const RangeBearing rb = relative_range_bearing(map_T_observer, map_T_target);
  if (rb.range_m > config.range_max_m || std::abs(rb.bearing_rad) > 0.5 * config.fov_rad) return false;
  const auto hit = world::cast_ray_closest(world, map_T_observer.translation(), map_T_target.translation(), observer);
  return hit && hit->fixture->GetBody() == target;
}

std::optional<RangeBearing> detect(const b2World& world, const b2Body* observer, const b2Body* target,
                                   const localization::Pose2& map_T_observer, const localization::Pose2& map_T_target,
                                   const CameraConfig& config, localization::Rng& rng) {
  if (!can_see(world, observer, target, map_T_observer, map_T_target, config)) return std::nullopt;
  const RangeBearing truth = relative_range_bearing(map_T_observer, map_T_target);
  const double range = truth.range_m + config.noise.sigma_range_rel * truth.range_m * rng.normal();
  const double bearing = localization::wrap_angle(truth.bearing_rad + config.noise.sigma_bearing_rad * rng.normal());
  return RangeBearing{std::max(range, 0.0), bearing};
}

}  // namespace cmcl::robots
