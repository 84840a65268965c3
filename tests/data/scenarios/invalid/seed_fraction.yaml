# expect: seed: expected a non-negative integer below 2^64, got '7.5'
format: cmcl-scenario
version: 1
environment: env1
seed: 7.5
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
