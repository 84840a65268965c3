# expect: robots[0].lidar.short_return_probability: expected a number in [0, 1], got -0.1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {short_return_probability: -0.1}
