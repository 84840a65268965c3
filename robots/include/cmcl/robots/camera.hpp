#pragma once
/// Forward camera that detects other robots (paper Sec. V-A): identity known, relative range and
/// bearing with zero-mean noise sigma_r = 0.05 r, sigma_theta = 0.03 rad.

#include "cmcl/core/pose.hpp"
#include "cmcl/core/random.hpp"
#include "cmcl/robots/sensors_config.hpp"
#include "cmcl/world/box2d_geometry.hpp"

#include <box2d/box2d.h>

#include <optional>

namespace cmcl::robots {

/// Range and bearing of a target's centre in the observer's frame.
struct RangeBearing {
  double range_m = 0.0;
  double bearing_rad = 0.0;  ///< counter-clockwise from the observer's x axis
};

/// True range and bearing of `map_T_target` seen from `map_T_observer`.
RangeBearing relative_range_bearing(const Pose2& map_T_observer, const Pose2& map_T_target);

/// Is the target's centre inside the field of view, within range, and in line of sight (the ray
/// between the two centres reaches the target's body before anything else)?
bool can_see(const world::RayCaster& rays, const b2Body* observer, const b2Body* target, const Pose2& map_T_observer,
             const Pose2& map_T_target, const CameraConfig& config);

/// A noisy detection when the target can be seen, else nothing (no random numbers drawn then).
std::optional<RangeBearing> detect(const world::RayCaster& rays, const b2Body* observer, const b2Body* target, const Pose2& map_T_observer,
                                   const Pose2& map_T_target, const CameraConfig& config, Rng& rng);

/// Whether a detection of a visible robot is kept: always at miss_probability 0 (no draw), else
/// unless one draw from `faults` falls below it.
bool detection_kept(const CameraConfig& config, Rng& faults);

/// A phantom: a detection of robot `target` where it is not.
struct FalseDetection {
  int target = 0;
  RangeBearing seen;
};

/// At most one phantom per frame, with probability false_detection_rate_hz / rate_hz (no draw at
/// rate 0): of one of the other `robots` robots than `observer`, uniformly, at a range uniform in
/// [0, range_max_m) and a bearing uniform over the field of view.
std::optional<FalseDetection> false_detection(const CameraConfig& config, int observer, int robots, Rng& faults);

}  // namespace cmcl::robots
