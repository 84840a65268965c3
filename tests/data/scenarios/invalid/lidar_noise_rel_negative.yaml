# expect: robots[0].lidar.noise_rel: expected a number >= 0, got -0.01
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {noise_rel: -0.01}
