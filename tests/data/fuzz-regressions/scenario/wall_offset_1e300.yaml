# expect: world.wall_offset_sigma_m: expected a standard deviation in [0, 1] m
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
world:
  wall_offset_sigma_m: 1e300
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
