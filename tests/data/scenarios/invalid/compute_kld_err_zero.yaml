# expect: compute.kld.err: expected a number in (0, 1], got 0
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
compute: {kld: {enabled: true, err: 0}}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
