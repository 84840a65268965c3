# expect: exchange.fusion: tempered needs fusion_beta, in (0, 1]
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 10
exchange: {fusion: tempered}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
