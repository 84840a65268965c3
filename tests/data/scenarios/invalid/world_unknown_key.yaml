# expect: world.walkers: unknown key
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: []}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
