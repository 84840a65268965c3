#pragma once
/// Drives a robot along the shortest path through its goals: pure pursuit on the A* polyline,
/// facing the direction of travel so the forward camera looks ahead.

#include "cmcl/core/pose.hpp"
#include "cmcl/robots/robot_body.hpp"
#include "cmcl/robots/sensors_config.hpp"
#include "cmcl/world/planner.hpp"

#include <span>
#include <vector>

namespace cmcl::robots {

/// Plans the path start -> goal 1 -> goal 2 ... once, then follows it. `space` must outlive it.
class PathFollower {
 public:
  /// Throws std::runtime_error when a leg has no path (scenarios are validated before).
  PathFollower(const DriveConfig& config, const world::Traversability& space, const Eigen::Vector2d& start_m,
               std::vector<Eigen::Vector2d> goals_m);

  /// Command for the current pose; `others_m` are the other robots' positions (for yielding).
  VelocityCommand update(const Pose2& map_T_robot, std::span<const Eigen::Vector2d> others_m, double dt_s);

  bool done() const { return done_; }
  /// The planned polyline, m.
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  /// Its length, m.
  double length_m() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

 private:
  /// Point at arc length `s` along the path.
  Eigen::Vector2d point_at(double s) const;
  /// Arc length of the path point closest to `p`, searched forward from the current progress.
  double project(const Eigen::Vector2d& p) const;

  DriveConfig config_;
  const world::Traversability* space_;  ///< where a robot may step aside to let another pass
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_;
  double progress_m_ = 0.0;
  double waited_s_ = 0.0;
  bool done_ = false;
};

}  // namespace cmcl::robots
