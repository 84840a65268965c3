# expect: robots[0].drive.yield_half_angle_rad: expected an angle in (0, pi] rad, got 4
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    drive: {yield_half_angle_rad: 4}
