# expect: steps_per_second: expected an integer in [1, 10000], got 0
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
steps_per_second: 0
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
