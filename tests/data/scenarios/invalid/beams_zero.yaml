# expect: robots[0].lidar.beams: expected an integer in [1, 100000], got 0
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {beams: 0}
