# expect: world.clutter.size_min_m: 0.8 m is above size_max_m (0.6 m)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {clutter: {count: 3, size_min_m: 0.8}}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
