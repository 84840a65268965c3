#include "cmcl/robots/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cmcl::robots {

PathFollower::PathFollower(const DriveConfig& config, const world::Traversability& space, const Eigen::Vector2d& start_m,
                           std::vector<Eigen::Vector2d> goals_m)
    : config_(config), space_(&space) {
  path_.push_back(start_m);
  Eigen::Vector2d from = start_m;
  for (const auto& goal : goals_m) {
    const auto leg = world::plan_path(space, from, goal);
    if (!leg) throw std::runtime_error("no path between two goals of a robot");
    path_.insert(path_.end(), leg->waypoints_m.begin() + 1, leg->waypoints_m.end());
    from = goal;
  }
  cumulative_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) cumulative_[i] = cumulative_[i - 1] + (path_[i] - path_[i - 1]).norm();
}

Eigen::Vector2d PathFollower::point_at(double s) const {
  if (s <= 0.0) return path_.front();
  if (s >= cumulative_.back()) return path_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());
  const double t = (s - cumulative_[i - 1]) / (cumulative_[i] - cumulative_[i - 1]);
  return path_[i - 1] + t * (path_[i] - path_[i - 1]);
}

double PathFollower::project(const Eigen::Vector2d& p) const {
  // Search only a window ahead of the progress, so a path passing near itself is not short-cut.
  const double window_end = progress_m_ + 2.0 * config_.lookahead_m + 0.5;
  double best_s = progress_m_;
  double best_d = (point_at(progress_m_) - p).norm();
  for (std::size_t i = 1; i < path_.size(); ++i) {
    if (cumulative_[i] < progress_m_) continue;
    if (cumulative_[i - 1] > window_end) break;
    const Eigen::Vector2d a = path_[i - 1], ab = path_[i] - path_[i - 1];
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0) continue;
    const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const double s = cumulative_[i - 1] + t * std::sqrt(len2);
    const double d = (a + t * ab - p).norm();
    if (s >= progress_m_ && s <= window_end && d < best_d) {
      best_d = d;
      best_s = s;
    }
  }
  return best_s;
}

VelocityCommand PathFollower::update(const Pose2& map_T_robot, std::span<const Eigen::Vector2d> others_m, double dt_s) {
  const Eigen::Vector2d p = map_T_robot.translation();
  if (done_) return {};
  const double total = cumulative_.back();
  progress_m_ = project(p);
  const double to_goal = (path_.back() - p).norm();
  if (to_goal < config_.goal_tolerance_m && total - progress_m_ < config_.lookahead_m) {
    done_ = true;
    return {};
  }

  // Pure pursuit: head for the point one look-ahead distance further along the path ...
  Eigen::Vector2d target = point_at(progress_m_ + config_.lookahead_m);
  // ... or beside it, to the right, when something is in the way (docs/models.md, "Traffic").
  if (config_.pass_offset_m > 0.0 && (target - p).norm() > 1e-9) {
    const Eigen::Vector2d ahead = (target - p).normalized();
    const Eigen::Vector2d right(ahead.y(), -ahead.x());
    const bool in_the_way = std::any_of(others_m.begin(), others_m.end(), [&](const Eigen::Vector2d& other) {
      const Eigen::Vector2d d = other - p;
      return d.dot(ahead) > 0.0 && d.dot(ahead) < config_.pass_distance_m && std::abs(d.dot(right)) < config_.pass_width_m;
    });
    for (int quarter = 4; in_the_way && quarter > 0; --quarter) {
      const Eigen::Vector2d aside = target + 0.25 * quarter * config_.pass_offset_m * right;
      if (space_->passable(aside) && space_->passable(0.5 * (p + aside))) {
        target = aside;
        break;
      }
    }
  }
  Eigen::Vector2d direction = target - p;
  if (direction.norm() < 1e-9) direction = path_.back() - p;
  direction.normalize();

  // Slow down for the final goal (comfortable deceleration of 0.5 m/s^2) ...
  double speed = std::min(config_.cruise_speed_mps, std::sqrt(2.0 * 0.5 * std::max(to_goal, 0.0)) + 0.05);
  // ... and for a robot close in front, waiting at most max_wait_s before going on.
  double yield = 1.0;
  for (const auto& other : others_m) {
    const Eigen::Vector2d d = other - p;
    const double dist = d.norm();
    if (dist < config_.yield_distance_m && dist > 1e-9 &&
        std::acos(std::clamp(d.dot(direction) / dist, -1.0, 1.0)) < config_.yield_half_angle_rad) {
      yield = std::min(yield, std::clamp((dist - 0.5) / (config_.yield_distance_m - 0.5), 0.0, 1.0));
    }
  }
  if (yield < 1.0) {
    waited_s_ += dt_s;
    if (waited_s_ > config_.max_wait_s) yield = 1.0;
  } else {
    waited_s_ = 0.0;
  }
  speed *= yield;

  // Omnidirectional base: translate along the path, turn to face the direction of travel.
  const double heading_error = wrap_angle(std::atan2(direction.y(), direction.x()) - map_T_robot.theta);
  const Eigen::Vector2d v_world = speed * direction;
  const double c = std::cos(map_T_robot.theta), s = std::sin(map_T_robot.theta);
  return {c * v_world.x() + s * v_world.y(), -s * v_world.x() + c * v_world.y(), config_.heading_gain * heading_error};
}

}  // namespace cmcl::robots
