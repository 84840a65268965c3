# expect: environment: cannot load the map:
format: cmcl-scenario
version: 1
environment: ../valid/minimal_env3.yaml
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
