format: cmcl-scenario
version: 1
name: env3_real_15
group: env3_real
environment: env3
seed: 4078606218
duration_s: 76
steps_per_second: 60
world: {clutter: {count: 4, size_min_m: 0.2, size_max_m: 0.4, clearance_m: 0.4}, wall_offset_sigma_m: 0.03}
robots:
  - name: A
    start: [-2.073, -1.8840000000000001, 2.2932]
    goals: [[-0.581, -1.254], [-1.794, 1.526], [1.689, -3.108]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01, noise_rel: 0.01, blocked_sectors_deg: [[330, 30]], dropout_probability: 0.02, max_range_probability: 0.01, short_return_probability: 0.03}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03, miss_probability: 0.1, false_detection_rate_hz: 0.05}
    odometry: {alpha: [0.02, 0.02, 0.03], scale_error: [0.02, -0.02, 0.03]}
  - name: B
    start: [2.041, -0.505, -2.1518]
    goals: [[-1.137, 1.7830000000000001], [0.5740000000000001, -1.939], [-1.037, 1.465]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01, noise_rel: 0.01, blocked_sectors_deg: [[330, 30]], dropout_probability: 0.02, max_range_probability: 0.01, short_return_probability: 0.03}
    camera: {enabled: false, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03, miss_probability: 0.1, false_detection_rate_hz: 0.05}
    odometry: {alpha: [0.02, 0.02, 0.03], scale_error: [0.02, -0.02, 0.03]}
