format: cmcl-scenario
version: 1
name: w10_env2_01
group: w10
environment: env2
seed: 2919056892
duration_s: 15
steps_per_second: 60
exchange: {direction: observer, max_sender_spread_m: 0, max_messages: 1}
robots:
  - name: A
    start: [3.4370000000000003, 8.097, -2.2817000000000003]
    goals: [[-10.475, -8.272]]
    filter: hypotheses
    tracking_sigma: [0.1, 0.1, 0.05]
    prior: [[3.4370000000000003, 8.097, -2.2817000000000003, 0.1], [-9.32, 1.2790000000000001, 0.7627, 0.3], [4.694, 3.7720000000000002, 2.0957, 0.3], [-9.950000000000001, -7.912, 1.4816, 0.3]]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [1.092, 6.998, -2.3967]
    goals: [[-7.675, 13.916]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: false, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
