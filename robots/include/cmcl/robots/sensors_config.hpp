#pragma once
/// Plain configuration of a robot's body, drive and sensors, with the paper's defaults
/// (docs/models.md). Units are in the names.

#include "cmcl/localization/detection_noise.hpp"

#include <array>
#include <vector>

namespace cmcl::robots {

/// DJI RoboMaster EP body and omnidirectional drive.
struct BodyConfig {
  double length_m = 0.32;  ///< along the robot's x axis
  double width_m = 0.24;   ///< along its y axis
  double mass_kg = 3.3;
  double max_speed_mps = 0.8;
  double max_accel_mps2 = 1.0;  ///< limit on the change of the commanded velocity
  double max_omega_radps = 2.0;
  double max_alpha_radps2 = 4.0;
};

/// Path following (pure pursuit on the A* path).
struct DriveConfig {
  double cruise_speed_mps = 0.4;
  double lookahead_m = 0.5;
  double goal_tolerance_m = 0.15;
  double heading_gain = 2.0;          ///< omega = gain * heading error, rad/s per rad
  double yield_distance_m = 0.9;      ///< slow down and wait for a robot closer than this in front
  double yield_half_angle_rad = 0.8;  ///< "in front": within this angle of the travel direction
  double max_wait_s = 4.0;            ///< then go on anyway (Box2D resolves the contact)
  double clearance_m = 0.25;          ///< inflation radius of the planner
  /// Keep right: with a robot or walker in the way (less than pass_width_m beside the path) closer
  /// than pass_distance_m ahead, pursue a point up to pass_offset_m to the right of the path, as
  /// far as the free space allows. Off (0) by default, so two-robot runs stay as the paper drove
  /// them; team scenarios turn it on (docs/models.md, "Traffic").
  double pass_offset_m = 0.0;
  double pass_distance_m = 2.0;  ///< not a scenario key
  double pass_width_m = 0.45;    ///< not a scenario key
};

/// Directions from `from_deg` counter-clockwise to `to_deg`, in the robot frame (0 deg: its x
/// axis), both in [0, 360]; from > to wraps through 0 deg.
struct AngleSector {
  double from_deg = 0.0;
  double to_deg = 0.0;
  bool operator==(const AngleSector&) const = default;
};

/// What goes wrong with a LiDAR (docs/models.md, "Imperfect sensors"); nothing by default. A beam
/// in a blocked sector is never cast; every other beam's ideal reading may then be dropped, read
/// max range or return short, with their probabilities (one draw per beam, so they exclude each
/// other: lidar.cpp, `with_faults`).
struct LidarFaults {
  std::vector<AngleSector> blocked_sectors;  ///< no returns there (the paper's arm left 300 deg)
  double dropout_probability = 0.0;          ///< a return lost: no hit
  double max_range_probability = 0.0;        ///< a reading of range_max_m, flagged as a return
  double short_return_probability = 0.0;     ///< a return uniform in [0, true range), as from unmapped things
  /// Whether a beam that is cast can be changed (and so draws from the faults' stream).
  bool any_beam_fault() const { return dropout_probability + max_range_probability + short_return_probability > 0.0; }
};

/// What goes wrong with a camera: a visible robot missed in a frame, and phantom detections of
/// another robot at a rate; nothing by default.
struct CameraFaults {
  double miss_probability = 0.0;         ///< a visible robot is not detected in a frame
  double false_detection_rate_hz = 0.0;  ///< phantoms per second, at most one per frame (at most rate_hz)
};

/// What goes wrong with odometry beyond its noise: a systematic scale error; none by default.
struct OdometryFaults {
  std::array<double, 3> scale_error{0.0, 0.0, 0.0};  ///< each increment component times (1 + e_i)
};

/// 2-D LiDAR: closest-hit ray casts, Gaussian range noise; no hit reads max range, flagged; then
/// its faults.
struct LidarConfig {
  int beams = 667;                     ///< over the field of view
  double fov_rad = 6.283185307179586;  ///< 360 deg; the paper's real robot saw 300 deg
  double range_max_m = 12.0;
  int rate_hz = 6;
  double noise_m = 0.01;   ///< range noise standard deviation
  double noise_rel = 0.0;  ///< plus this fraction of the range
  LidarFaults faults;
};

/// Forward camera that detects other robots: range and bearing with range-dependent noise; then
/// its faults.
struct CameraConfig {
  double fov_rad = 1.780235837034216;  ///< 102 deg horizontal
  double range_max_m = 10.0;
  int rate_hz = 5;
  localization::DetectionNoise noise;  ///< sigma_r = 0.05 r, sigma_bearing = 0.03 rad; fusion models the same
  CameraFaults faults;
  /// The range error's magnitude only, |N(0, sigma_r^2)|: the original's always-positive error (docs/original.md, B6).
  bool half_normal_range = false;
};

/// Odometry integrated from the body's true motion, scaled by its faults, with noise proportional
/// to it: each increment's component i gets variance alpha_i^2 * |u_i| * (1 m or 1 rad), so the
/// drift's variance grows with distance travelled and does not depend on the step rate.
struct OdometryConfig {
  std::array<double, 3> alpha{0.02, 0.02, 0.03};  ///< forward, sideways, rotation
  OdometryFaults faults;
};

}  // namespace cmcl::robots
