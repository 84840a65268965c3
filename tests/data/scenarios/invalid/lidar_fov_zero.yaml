# expect: robots[0].lidar.fov_deg: expected a field of view in (0, 360] degrees, got 0
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {fov_deg: 0}
