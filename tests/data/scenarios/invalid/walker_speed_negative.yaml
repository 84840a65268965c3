# expect: world.walkers[0].speed_mps: expected a number > 0, got -1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{speed_mps: -1, path: [[0, 3.5], [2, 3.5]]}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
