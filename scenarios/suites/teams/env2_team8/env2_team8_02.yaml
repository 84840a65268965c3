format: cmcl-scenario
version: 1
name: env2_team8_02
environment: env2
seed: 3791927458
duration_s: 126
steps_per_second: 60
robots:
  - name: A
    start: [4.045, 2.2600000000000002, 2.3932]
    goals: [[-4.5600000000000005, 13.925]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [2.062, 1.176, -3.1381]
    goals: [[0.272, -0.767]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: C
    start: [-0.20700000000000002, 14.338000000000001, -1.5813000000000001]
    goals: [[6.889, -4.809]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: D
    start: [0.96, -3.378, 3.1375]
    goals: [[-8.002, -8.499]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: E
    start: [-2.201, 3.54, -1.7765000000000002]
    goals: [[-2.715, -5.144]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: F
    start: [-4.073, 8.923, -0.7854]
    goals: [[6.088, -5.0200000000000005]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: G
    start: [-9.837, -8.551, 2.5415]
    goals: [[-9.872, 3.064]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: H
    start: [-0.089, -0.005, -0.7885000000000001]
    goals: [[11.218, -4.095]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
