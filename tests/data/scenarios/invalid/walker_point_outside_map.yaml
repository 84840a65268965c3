# expect: world.walkers[0].path[1]: (200, 3.5) is outside the map, which covers x in [-16, 16] and y in [-16, 16] m
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{path: [[0, 3.5], [200, 3.5]]}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
