# expect: name: expected a name of letters, digits, '_' or '-', got 'a,b'
format: cmcl-scenario
version: 1
name: "a,b"
environment: env1
seed: 1
duration_s: 10
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
