# expect: duration_s: expected a duration in (0, 3600] s
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 1e9
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
