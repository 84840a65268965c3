# expect: name: expected a name of letters, digits, '_' or '-', got 'x/y'
format: cmcl-scenario
version: 1
name: "x/y"
environment: env1
seed: 1
duration_s: 10
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
