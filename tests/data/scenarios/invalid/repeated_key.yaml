# expect: seed: repeated key, first given on line 5
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
seed: 8
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
