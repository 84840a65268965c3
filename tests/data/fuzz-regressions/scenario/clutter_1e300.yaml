# expect: world.clutter.size_max_m: expected a side in [0.01, 50] m
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
world:
  clutter: {count: 2, size_min_m: 0.2, size_max_m: 1e300}
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
