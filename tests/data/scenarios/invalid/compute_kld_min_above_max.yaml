# expect: compute.kld.min_particles: expected at most max_particles, 500, got 600
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
compute: {kld: {enabled: true, min_particles: 600, max_particles: 500}}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
