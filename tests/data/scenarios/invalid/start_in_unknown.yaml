# expect: robots[0].start: (2.025, 0.025) is in unknown space
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [2.025, 0.025, 0]
    goals: [[10, 3.5]]
