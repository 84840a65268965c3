# expect: world.crowd: unknown key
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {crowd: []}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
