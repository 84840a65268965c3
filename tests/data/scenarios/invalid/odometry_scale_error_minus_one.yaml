# expect: robots[0].odometry.scale_error[0]: expected a number in (-1, 1], got -1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    odometry: {scale_error: [-1, 0, 0]}
