#pragma once
/// How a walker moves: along its closed loop at constant speed, stopping while a robot stands
/// close in front of it (docs/scenario-format.md, "People").

#include "cmcl/scenarios/scenario.hpp"

#include <Eigen/Core>
#include <span>
#include <vector>

namespace cmcl::sim {

class WalkerRoute {
 public:
  explicit WalkerRoute(const scenarios::WalkerSpec& walker);

  /// The position at arc length `s_m` along the loop, wrapped.
  Eigen::Vector2d at(double s_m) const;
  /// The arc length after one step of `dt_s` from `s_m`: unchanged while a robot centre of
  /// `robots_m` is within kStopDistanceM of the walker's edge and within 60 degrees of its way.
  double advance(double s_m, std::span<const Eigen::Vector2d> robots_m, double dt_s) const;
  double loop_length_m() const { return cumulative_.back(); }

  static constexpr double kStopDistanceM = 0.5;

 private:
  /// Index i of the leg loop_[i - 1] -> loop_[i] holding arc length s (in [0, length)).
  std::size_t leg(double s_m) const;

  std::vector<Eigen::Vector2d> loop_;  ///< the path with its first point again at the end
  std::vector<double> cumulative_;     ///< arc length at each point of `loop_`
  double speed_mps_;
  double radius_m_;
};

}  // namespace cmcl::sim
