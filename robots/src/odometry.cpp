#include "cmcl/robots/odometry.hpp"

#include <cmath>

namespace cmcl::robots {

void Odometry::update(const localization::Pose2& map_T_robot) {
  const localization::Pose2 u = localization::relative_motion(true_prev_, map_T_robot);
  true_prev_ = map_T_robot;
  // Variance alpha_i^2 * |u_i| per increment (per metre or radian travelled), so the drift does not
  // depend on how finely the motion is sampled.
  const auto noisy = [&](double value, double alpha) { return value + alpha * std::sqrt(std::abs(value)) * rng_.normal(); };
  const localization::Pose2 noisy_u{noisy(u.x, config_.alpha[0]), noisy(u.y, config_.alpha[1]), noisy(u.theta, config_.alpha[2])};
  odom_T_robot_ = odom_T_robot_ * noisy_u;
}

}  // namespace cmcl::robots
