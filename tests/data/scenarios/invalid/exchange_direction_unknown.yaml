# expect: exchange.direction: expected one of observer, mutual, got 'both'
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 10
exchange: {direction: both}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
