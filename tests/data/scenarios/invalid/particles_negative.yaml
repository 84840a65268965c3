# expect: particles: expected an integer in [1, 10000000], got -100
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
particles: -100
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
