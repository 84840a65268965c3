# expect: world.removed[0]: expected a convex polygon with an area, its points in order around it
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {removed: [[[0, 0], [2, 0], [1, 0.2], [2, 1], [0, 1]]]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
