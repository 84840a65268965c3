# expect: robots[0].start[2]: expected a number, got 'north'
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, north]
    goals: [[10, 3.5]]
