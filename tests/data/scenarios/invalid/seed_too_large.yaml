# expect: seed: expected a non-negative integer below 2^64, got '18446744073709551616'
format: cmcl-scenario
version: 1
environment: env1
seed: 18446744073709551616
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
