# expect: world.objects[0]: expected a convex polygon of 3 to 8 points [x, y], got 2 points
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {objects: [[[0, 0], [1, 0]]]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
