# expect: robots[0].goals[0]: (0, -8.7) is closer than drive.clearance_m (0.25 m) to a wall or unknown space
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[0, -8.7]]
