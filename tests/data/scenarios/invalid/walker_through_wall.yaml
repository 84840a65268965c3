# expect: world.walkers[0].path[1]: the walk from (0, 3.5) to (0, -8) passes through a wall or closer than radius_m (0.25 m) to one, near (0, -5.48)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{path: [[0, 3.5], [0, -8]]}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
