format: cmcl-scenario
version: 1
name: env2_team8_00
environment: env2
seed: 887941598
duration_s: 124
steps_per_second: 60
robots:
  - name: A
    start: [1.615, 8.94, -2.3423000000000003]
    goals: [[-8.312, -8.766]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [-2.315, 5.322, 2.4181]
    goals: [[-8.867, 8.484]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: C
    start: [-5.494, -7.008, -2.0042]
    goals: [[-9.194, -9.808]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: D
    start: [-11.097, -10.963000000000001, -0.037200000000000004]
    goals: [[-0.561, -4.057]]
    filter: tracking
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: E
    start: [0.8210000000000001, -3.406, 1.5689000000000002]
    goals: [[-0.088, 11.193]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: F
    start: [-3.7960000000000003, 10.806000000000001, -0.4117]
    goals: [[-0.313, -5.155]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: G
    start: [-3.305, 13.409, -0.8478]
    goals: [[-0.531, 2.785]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: H
    start: [-1.408, 8.472, -2.3951000000000002]
    goals: [[-12.929, -6.5040000000000004]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, pass_offset_m: 0.3, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
