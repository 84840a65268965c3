# expect: group: expected a name of letters, digits, '_' or '-', got 'env3 real'
format: cmcl-scenario
version: 1
group: env3 real
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
