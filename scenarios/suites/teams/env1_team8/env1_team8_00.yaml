format: cmcl-scenario
version: 1
name: env1_team8_00
environment: env1
seed: 3140349623
duration_s: 110
steps_per_second: 60
robots:
  - name: A
    start: [2.716, -3.032, 0.785]
    goals: [[9.09, 1.931]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [4.122, -0.497, -0.48600000000000004]
    goals: [[7.784, -2.0460000000000003]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: C
    start: [8.18, 6.034, -2.3549]
    goals: [[-6.039, -6.682]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: D
    start: [1.048, -4.597, 2.3603]
    goals: [[-1.5310000000000001, 3.755]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: E
    start: [10.136000000000001, -3.402, -3.1374]
    goals: [[-12.701, -4.1370000000000005]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: F
    start: [-3.783, 2.094, 0.4909]
    goals: [[7.561, 4.15]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: G
    start: [6.989, -2.882, -2.5500000000000003]
    goals: [[-2.691, -5.6690000000000005]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: H
    start: [4.978, 2.149, 2.6855]
    goals: [[-0.07200000000000001, 3.04]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
