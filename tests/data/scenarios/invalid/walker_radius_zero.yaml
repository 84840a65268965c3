# expect: world.walkers[0].radius_m: expected a radius in (0, 2] m, got 0
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{radius_m: 0, path: [[0, 3.5], [2, 3.5]]}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
