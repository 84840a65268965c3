# A map of its own, given relative to this file; a slower physics rate
format: cmcl-scenario
version: 1
name: through_the_door
environment: maps/two_rooms.yaml
seed: 18446744073709551615
duration_s: 30
steps_per_second: 30
robots:
  - name: left
    start: [1, 1, 0]
    goals: [[5, 1], [1.5, 3.2]]
    lidar: {rate_hz: 15, noise_m: 0}
    camera: {rate_hz: 10}
    drive: {clearance_m: 0.2, yield_half_angle_rad: 3.141592653589793}
