#pragma once
/// Wheel odometry: the body's true motion integrated with noise proportional to it.

#include "cmcl/core/pose.hpp"
#include "cmcl/core/random.hpp"
#include "cmcl/robots/sensors_config.hpp"

namespace cmcl::robots {

/// Integrates true body motion into a drifting odometry pose (frame "odom", which starts at the
/// robot's true start pose).
class Odometry {
 public:
  Odometry(const OdometryConfig& config, const Pose2& map_T_start, Rng rng)
      : config_(config), true_prev_(map_T_start), odom_T_robot_(map_T_start), rng_(rng) {}

  /// Advances by the true motion from the previous true pose to `map_T_robot`.
  void update(const Pose2& map_T_robot);

  /// The current odometry pose.
  const Pose2& pose() const { return odom_T_robot_; }

 private:
  OdometryConfig config_;
  Pose2 true_prev_;
  Pose2 odom_T_robot_;
  Rng rng_;
};

}  // namespace cmcl::robots
