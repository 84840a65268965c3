# expect: compute.beams: unknown key, expected one of: max_beams, kld
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
compute: {beams: 60}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
