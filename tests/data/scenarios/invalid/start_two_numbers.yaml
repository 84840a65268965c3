# expect: robots[0].start: expected a list of 3 numbers, got a list of 2
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5]
    goals: [[10, 3.5]]
