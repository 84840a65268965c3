# expect: robots[0].start: (0, 12) is in unknown space
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [0, 12, 0]
    goals: [[10, 3.5]]
