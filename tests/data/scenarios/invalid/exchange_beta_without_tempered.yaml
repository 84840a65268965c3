# expect: exchange.fusion_beta: fusion_beta is the exponent of fusion: tempered only
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 10
exchange: {fusion: gated, fusion_beta: 0.5}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
