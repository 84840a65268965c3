# A pair in Env1 for 3 s: the bag of the invalid-bag corpus (tests/data/bags/invalid)
format: cmcl-scenario
version: 1
name: tiny
environment: env1
seed: 42
duration_s: 3
steps_per_second: 60
particles: 200
robots:
  - name: A
    start: [-12.0, 3.5, 1.5707963267948966]
    goals: [[10.0, 3.5], [-13, -7]]
    filter: tracking
    tracking_sigma: [0.2, 0.15, 0.1]
    lidar: {beams: 300, fov_deg: 300, rate_hz: 10}
    camera: {fov_deg: 90, range_max_m: 8, rate_hz: 12}
  - name: B_2
    start: [-13, -7, -3.0]
    goals: [[10, 7]]
    filter: delocalized
    body: {max_speed_mps: 1.2, mass_kg: 4}
    drive: {cruise_speed_mps: 0.6, clearance_m: 0.3}
    camera: {enabled: false}
    odometry: {alpha: [0.05, 0.04, 0]}
