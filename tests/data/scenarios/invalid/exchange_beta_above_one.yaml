# expect: exchange.fusion_beta: expected a number in (0, 1], got 2
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 10
exchange: {fusion: tempered, fusion_beta: 2}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
