# expect: world.wall_offset_sigma_m: expected a standard deviation in [0, 1] m, got -0.1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {wall_offset_sigma_m: -0.1}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
