format: cmcl-scenario
version: 1
name: w40_env1_02
group: w40
environment: env1
seed: 2341601714
duration_s: 15
steps_per_second: 60
exchange: {direction: observer, max_sender_spread_m: 0, max_messages: 1}
robots:
  - name: A
    start: [-2.964, 2.1590000000000003, -0.7815000000000001]
    goals: [[6.539, -0.326]]
    filter: hypotheses
    tracking_sigma: [0.1, 0.1, 0.05]
    prior: [[-2.964, 2.1590000000000003, -0.7815000000000001, 0.4], [-1.872, -2.371, -0.6447, 0.19999999999999998], [-6.388, 1.565, -1.3573000000000002, 0.19999999999999998], [-13.971, 4.651, -1.6354000000000002, 0.19999999999999998]]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: true, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
  - name: B
    start: [-1.96, 0.72, 0.215]
    goals: [[-9.11, 2.444]]
    filter: delocalized
    tracking_sigma: [0.1, 0.1, 0.05]
    body: {length_m: 0.32, width_m: 0.24, mass_kg: 3.3, max_speed_mps: 0.8, max_accel_mps2: 1, max_omega_radps: 2, max_alpha_radps2: 4}
    drive: {cruise_speed_mps: 0.4, lookahead_m: 0.5, goal_tolerance_m: 0.15, heading_gain: 2, yield_distance_m: 0.9, yield_half_angle_rad: 0.8, max_wait_s: 4, clearance_m: 0.25}
    lidar: {beams: 667, fov_deg: 360, range_max_m: 12, rate_hz: 6, noise_m: 0.01}
    camera: {enabled: false, fov_deg: 102, range_max_m: 10, rate_hz: 5, sigma_range_rel: 0.05, sigma_bearing_rad: 0.03}
    odometry: {alpha: [0.02, 0.02, 0.03]}
