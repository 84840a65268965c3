# expect: name: expected a name of letters, digits, '_' or '-', got '../../escaped'
format: cmcl-scenario
version: 1
name: "../../escaped"
environment: env1
seed: 1
duration_s: 10
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
