# expect: duration_s: expected a duration in (0, 3600] s, got -5
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: -5
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
