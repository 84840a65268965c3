format: cmcl-scenario
version: 1
name: env1_team4_02
environment: env1
seed: 2213625659
duration_s: 145
steps_per_second: 60
robots:
  - name: A
    start: [-14.274000000000001, -2.959, -0.0291]
    goals: [[12.116, 6.394]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [13.174, 3.5180000000000002, -2.3617]
    goals: [[11.173, -0.582]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: C
    start: [-0.996, 3.579, -0.6502]
    goals: [[13.372, 1.252]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: D
    start: [-3.911, 4.74, -1.065]
    goals: [[14.27, -0.378]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
