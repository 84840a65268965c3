#include "cmcl/scenarios/perturb.hpp"

namespace cmcl::scenarios {

const std::vector<PerturbProfile>& perturb_profiles() {
  // A lab as the paper's real runs met it (Sec. V-B, VI-A): things on the floor that no map has,
  // walls a couple of centimetres off the plan, a LiDAR that misses and returns short, a camera
  // that misses and now and then sees a robot that is not there, odometry a few percent off.
  static const std::vector<PerturbProfile> profiles{{
      .name = "realistic",
      .clutter = {.count = 10, .size_min_m = 0.2, .size_max_m = 0.6, .clearance_m = 0.5},
      .wall_offset_sigma_m = 0.02,
      .lidar_noise_rel = 0.01,
      .lidar_dropout_probability = 0.02,
      .lidar_max_range_probability = 0.01,
      .lidar_short_return_probability = 0.03,
      .camera_miss_probability = 0.1,
      .camera_false_detection_rate_hz = 0.05,
      .odometry_scale_error = {0.02, -0.02, 0.03},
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
