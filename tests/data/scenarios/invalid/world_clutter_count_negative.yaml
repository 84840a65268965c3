# expect: world.clutter.count: expected an integer in [0, 1000], got -1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {clutter: {count: -1}}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
