# expect: compute.max_beams: expected an integer in [0, 100000], got -1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
compute: {max_beams: -1}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
