# expect: robots[0].start: (-100, 0) is outside the map, which covers x in [-16, 16] and y in [-16, 16] m
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-100, 0, 0]
    goals: [[10, 3.5]]
