#pragma once
/// SE(2) poses and the helpers the filter needs: compose, inverse, relative motion, angle wrap.

#include <Eigen/Core>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace cmcl {

/// Angle wrapped to [-pi, pi), rad. One step of 2 pi covers sums of two wrapped angles (the hot
/// case, BM_Predict_10000); anything farther goes through fmod.
inline double wrap_angle(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  if (angle_rad >= kPi && angle_rad < 3.0 * kPi) return angle_rad - kTwoPi;
  if (angle_rad < -kPi && angle_rad >= -3.0 * kPi) return angle_rad + kTwoPi;
  double a = std::fmod(angle_rad + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  const double wrapped = a - kPi;
  return wrapped < kPi ? wrapped : -kPi;
}

/// Whether two points are the same to the bit (a copy, not merely equal: -0 differs from +0).
inline bool same_bits(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::bit_cast<std::uint64_t>(a.x()) == std::bit_cast<std::uint64_t>(b.x()) &&
         std::bit_cast<std::uint64_t>(a.y()) == std::bit_cast<std::uint64_t>(b.y());
}

/// cos and sin of angles that often repeat the one before (the copies a resampled set holds side
/// by side): the library is asked again only when the angle's bits change, so the values are its own.
class RepeatedCosSin {
 public:
  void operator()(double angle_rad, double& c, double& s) {
    const auto bits = std::bit_cast<std::uint64_t>(angle_rad);
    if (!known_ || bits != bits_) known_ = true, bits_ = bits, cos_ = std::cos(angle_rad), sin_ = std::sin(angle_rad);
    c = cos_, s = sin_;
  }

 private:
  bool known_ = false;
  std::uint64_t bits_ = 0;
  double cos_ = 0.0, sin_ = 0.0;
};

/// A planar rigid transform `a_T_b`: the pose of frame b in frame a (x, y in m, theta in rad).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Eigen::Vector2d translation() const { return {x, y}; }

  /// a_T_c = a_T_b * b_T_c.
  Pose2 operator*(const Pose2& b_T_c) const { return compose(b_T_c, std::cos(theta), std::sin(theta)); }
  /// The same, given c = cos(theta) and s = sin(theta).
  Pose2 compose(const Pose2& b_T_c, double c, double s) const {
    return {x + c * b_T_c.x - s * b_T_c.y, y + s * b_T_c.x + c * b_T_c.y, wrap_angle(theta + b_T_c.theta)};
  }
  /// b_T_a from a_T_b.
  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
  }
  /// Maps a point given in frame b into frame a.
  Eigen::Vector2d transform(const Eigen::Vector2d& p_b) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p_b.x() - s * p_b.y(), y + s * p_b.x() + c * p_b.y()};
  }
};

/// Motion from `map_T_prev` to `map_T_next` in the frame of `prev`: (forward, sideways, rotation),
/// the proper SE(2) difference prev^-1 * next, rotation wrapped.
inline Pose2 relative_motion(const Pose2& map_T_prev, const Pose2& map_T_next) { return map_T_prev.inverse() * map_T_next; }

}  // namespace cmcl
