#pragma once
/// A RoboMaster body in a Box2D world, driven by body-frame velocity commands.

#include "cmcl/core/pose.hpp"
#include "cmcl/robots/sensors_config.hpp"

#include <box2d/box2d.h>

namespace cmcl::robots {

/// Body-frame velocity command of an omnidirectional base.
struct VelocityCommand {
  double vx_mps = 0.0;       ///< forward
  double vy_mps = 0.0;       ///< left
  double omega_radps = 0.0;  ///< counter-clockwise
};

/// A dynamic Box2D body with the RoboMaster footprint; it collides with walls and other robots.
class RobotBody {
 public:
  RobotBody(b2World& world, const BodyConfig& config, const Pose2& map_T_start);
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;
  RobotBody(RobotBody&&) = default;
  RobotBody& operator=(RobotBody&&) = default;

  /// Sets the body's velocity towards `command`, changing it by at most the configured
  /// acceleration limits over `dt_s`. Call once per physics step, before b2World::Step.
  void apply(const VelocityCommand& command, double dt_s);

  /// True pose in the map frame.
  Pose2 pose() const;
  /// Current world-frame velocity, m/s.
  Eigen::Vector2d velocity_mps() const;
  const b2Body* body() const { return body_; }
  const BodyConfig& config() const { return config_; }

 private:
  BodyConfig config_;
  b2Body* body_;
};

}  // namespace cmcl::robots
