# expect: world.walkers[0].path[0]: the walker starts less than 0.45 m (its radius and A's half diagonal) from A's start
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
world: {walkers: [{path: [[-12, 3.6], [-10, 3.6]]}]}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
