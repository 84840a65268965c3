# expect: robots[1].name: duplicate robot name 'A', also robots[0]
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
  - name: A
    start: [-13, -7, 0]
    goals: [[10, 3.5]]
