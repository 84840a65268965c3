# expect: robots[0].odometry.alpha[1]: expected a number >= 0, got -0.02
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    odometry: {alpha: [0.02, -0.02, 0.03]}
