# expect: robots[0].start: (-12, -1.825) is in a wall or obstacle
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, -1.825, 0]
    goals: [[10, 3.5]]
