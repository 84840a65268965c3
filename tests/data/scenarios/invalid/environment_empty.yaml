# expect: environment: expected env1, env2, env3 or a map path, got ''
format: cmcl-scenario
version: 1
environment: ''
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
