# expect: robots[0].lidar.max_range_probability: fault probabilities sum above 1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {dropout_probability: 0.6, max_range_probability: 0.5}
