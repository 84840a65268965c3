# expect: robots[0].name: expected a name of letters, digits, '_' or '-', got 'robot A'
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: robot A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
