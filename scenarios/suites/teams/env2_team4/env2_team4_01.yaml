format: cmcl-scenario
version: 1
name: env2_team4_01
environment: env2
seed: 1625784255
duration_s: 114
steps_per_second: 60
robots:
  - name: A
    start: [2.769, -1.573, 2.3522000000000003]
    goals: [[-12.847, -9.293000000000001]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [0.202, 2.3890000000000002, -3.1045000000000003]
    goals: [[-8.512, 2.573]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: C
    start: [-10.249, 10.406, -1.5689000000000002]
    goals: [[-11.275, -11.542]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: D
    start: [-9.478, -9.254, 1.5698]
    goals: [[-13.066, -2.56]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
