# expect: robots[0].prior[0]: expected a list of 4 numbers, got a list of 3
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    filter: hypotheses
    prior: [[-12, 3.5, 0]]
