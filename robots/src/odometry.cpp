#include "cmcl/robots/odometry.hpp"

#include <cmath>

namespace cmcl::robots {

void Odometry::update(const Pose2& map_T_robot) {
  const Pose2 u = relative_motion(true_prev_, map_T_robot);
  true_prev_ = map_T_robot;
  // Variance alpha_i^2 * |u_i| per increment (per metre or radian travelled), so the drift does not
  // depend on how finely the motion is sampled.
  // A systematic scale error multiplies the increment (exactly 1 at its default of 0).
  const auto noisy = [&](double value, int i) {
    return value * (1.0 + config_.faults.scale_error[i]) + config_.alpha[i] * std::sqrt(std::abs(value)) * rng_.normal();
  };
  const Pose2 noisy_u{noisy(u.x, 0), noisy(u.y, 1), noisy(u.theta, 2)};
  odom_T_robot_ = odom_T_robot_ * noisy_u;
}

}  // namespace cmcl::robots
