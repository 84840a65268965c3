#include "cmcl/robots/robot_body.hpp"

#include <algorithm>
#include <cmath>

namespace cmcl::robots {

RobotBody::RobotBody(b2World& world, const BodyConfig& config, const Pose2& map_T_start) : config_(config) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(map_T_start.x), static_cast<float>(map_T_start.y));
  def.angle = static_cast<float>(map_T_start.theta);
  def.bullet = false;
  body_ = world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * config.length_m), static_cast<float>(0.5 * config.width_m));
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = static_cast<float>(config.mass_kg / (config.length_m * config.width_m));
  fixture.friction = 0.3f;
  fixture.restitution = 0.0f;
  body_->CreateFixture(&fixture);
}

void RobotBody::apply(const VelocityCommand& command, double dt_s) {
  const double theta = body_->GetAngle();
  const double c = std::cos(theta), s = std::sin(theta);
  // Desired world-frame velocity, limited to the maximum speed.
  Eigen::Vector2d target(c * command.vx_mps - s * command.vy_mps, s * command.vx_mps + c * command.vy_mps);
  if (target.norm() > config_.max_speed_mps) target *= config_.max_speed_mps / target.norm();
  const double omega_target = std::clamp(command.omega_radps, -config_.max_omega_radps, config_.max_omega_radps);

  // Acceleration limits relative to the body's actual velocity (after contacts).
  const Eigen::Vector2d current = velocity_mps();
  Eigen::Vector2d change = target - current;
  const double max_change = config_.max_accel_mps2 * dt_s;
  if (change.norm() > max_change) change *= max_change / change.norm();
  const double omega = body_->GetAngularVelocity();
  const double max_omega_change = config_.max_alpha_radps2 * dt_s;
  const double omega_next = omega + std::clamp(omega_target - omega, -max_omega_change, max_omega_change);

  const Eigen::Vector2d next = current + change;
  body_->SetLinearVelocity(b2Vec2(static_cast<float>(next.x()), static_cast<float>(next.y())));
  body_->SetAngularVelocity(static_cast<float>(omega_next));
}

Pose2 RobotBody::pose() const {
  const b2Vec2 p = body_->GetPosition();
  return {p.x, p.y, wrap_angle(body_->GetAngle())};
}

Eigen::Vector2d RobotBody::velocity_mps() const {
  const b2Vec2 v = body_->GetLinearVelocity();
  return {v.x, v.y};
}

}  // namespace cmcl::robots
