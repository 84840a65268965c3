# expect: world.walkers[0].path: the walk from (0, -8) to (0, 3.5) passes through a wall or closer than radius_m (0.25 m) to one, near (0, -6.38) (the loop back to the first point)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{path: [[0, 3.5], [0.025, -0.775], [-1.475, -2.275], [-1.475, -4.575], [-1.525, -4.625], [-1.525, -6.425], [0, -8]]}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
