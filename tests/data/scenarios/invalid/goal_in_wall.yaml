# expect: robots[0].goals[1]: (0, -8.975) is in a wall or obstacle
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5], [0, -8.975]]
