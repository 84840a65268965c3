# expect: exchange.fusion: expected one of product, proposal_only, tempered, gated, got 'average'
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 10
exchange: {fusion: average}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
