# expect: robots[0].lidar.blocked_sectors_deg[0][1]: expected an angle in [0, 360] degrees, got 400
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {blocked_sectors_deg: [[150, 400]]}
