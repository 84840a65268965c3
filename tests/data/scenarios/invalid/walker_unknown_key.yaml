# expect: world.walkers[0].loop: unknown key, expected one of: radius_m, speed_mps, path
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{path: [[0, 3.5], [2, 3.5]], loop: true}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
