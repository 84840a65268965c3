# expect: seed: expected a non-negative integer below 2^64, got 'seven'
format: cmcl-scenario
version: 1
environment: env1
seed: seven
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
