#include "cmcl/sim/walker_route.hpp"

#include <algorithm>
#include <cmath>

namespace cmcl::sim {

WalkerRoute::WalkerRoute(const scenarios::WalkerSpec& walker)
    : loop_(walker.path), speed_mps_(walker.speed_mps), radius_m_(walker.radius_m) {
  loop_.push_back(walker.path.front());
  cumulative_.assign(loop_.size(), 0.0);
  for (std::size_t i = 1; i < loop_.size(); ++i) cumulative_[i] = cumulative_[i - 1] + (loop_[i] - loop_[i - 1]).norm();
}

std::size_t WalkerRoute::leg(double s_m) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s_m);
  return std::clamp<std::size_t>(static_cast<std::size_t>(it - cumulative_.begin()), 1, loop_.size() - 1);
}

Eigen::Vector2d WalkerRoute::at(double s_m) const {
  const double length = loop_length_m();
  if (length <= 0.0) return loop_.front();
  const double s = std::fmod(s_m, length);
  const std::size_t i = leg(s);
  const double span = cumulative_[i] - cumulative_[i - 1];
  const double t = span > 0.0 ? (s - cumulative_[i - 1]) / span : 0.0;
  return loop_[i - 1] + t * (loop_[i] - loop_[i - 1]);
}

double WalkerRoute::advance(double s_m, std::span<const Eigen::Vector2d> robots_m, double dt_s) const {
  const double length = loop_length_m();
  if (length <= 0.0) return s_m;
  const double s = std::fmod(s_m, length);
  const std::size_t i = leg(s);
  const Eigen::Vector2d p = at(s), way = (loop_[i] - loop_[i - 1]).normalized();
  for (const Eigen::Vector2d& robot : robots_m) {
    const Eigen::Vector2d d = robot - p;
    const double dist = d.norm();
    if (dist < radius_m_ + kStopDistanceM && d.dot(way) > 0.5 * dist) return s;  // cos 60 degrees
  }
  return std::fmod(s + speed_mps_ * dt_s, length);
}

}  // namespace cmcl::sim
