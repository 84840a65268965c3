# expect: world.walkers[0].path: missing required key
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{speed_mps: 1}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
