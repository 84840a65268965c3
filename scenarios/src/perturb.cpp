#include "cmcl/scenarios/perturb.hpp"

namespace cmcl::scenarios {

const std::vector<PerturbProfile>& perturb_profiles() {
  // A lab as the paper's real runs met it (Sec. V-B, VI-A): things on the floor that no map has,
  // walls a couple of centimetres off the plan, a LiDAR that misses and returns short, a camera that misses and now and then sees a robot
  // that is not there, wheels whose odometry is a few percent off.
  static const std::vector<PerturbProfile> profiles{{
      "realistic",
      ClutterSpec{10, 0.2, 0.6, 0.5},
      0.02,
      0.01,
      0.02,
      0.01,
      0.03,
      0.1,
      0.05,
      {0.02, -0.02, 0.03},
  }};
  return profiles;
}

Scenario perturbed(const Scenario& scenario, const PerturbProfile& profile) {
  Scenario out = scenario;
  out.world.clutter = profile.clutter;
  out.world.wall_offset_sigma_m = profile.wall_offset_sigma_m;
  for (RobotSpec& robot : out.robots) {
    robot.lidar.noise_rel = profile.lidar_noise_rel;
    robot.lidar.dropout_probability = profile.lidar_dropout_probability;
    robot.lidar.max_range_probability = profile.lidar_max_range_probability;
    robot.lidar.short_return_probability = profile.lidar_short_return_probability;
    robot.camera.miss_probability = profile.camera_miss_probability;
    robot.camera.false_detection_rate_hz = profile.camera_false_detection_rate_hz;
    robot.odometry.scale_error = profile.odometry_scale_error;
  }
  return out;
}

}  // namespace cmcl::scenarios
