# expect: robots[0].odometry.beta: unknown key
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    odometry: {beta: [0.1, 0.1, 0.1]}
