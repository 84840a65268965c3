# expect: version: expected an integer in [1, 1], got 2
format: cmcl-scenario
version: 2
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
