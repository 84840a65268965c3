format: cmcl-scenario
version: 1
name: w10_env2_04
group: w10
environment: env2
seed: 3805687840
duration_s: 15
steps_per_second: 60
exchange: {direction: observer, max_sender_spread_m: 0, max_messages: 1}
robots:
  - name: A
    start: [-11.163, -7.371, -0.0009000000000000001]
    goals: [[8.326, 0.812]]
    filter: hypotheses
    tracking_sigma: [0.1, 0.1, 0.05]
    prior: [[-11.163, -7.371, -0.0009000000000000001, 0.1], [-7.718, -8.625, -2.9565, 0.3], [-0.049, -5.178, -1.1498000000000002, 0.3], [0.856, -2.153, -0.8051, 0.3]]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [-7.82, -9.11, 1.9682000000000002]
    goals: [[0.227, 13.573]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: false, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
