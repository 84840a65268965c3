# expect: compute.kld.enabled: expected true or false, got 'maybe'
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
compute: {kld: {enabled: maybe}}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
