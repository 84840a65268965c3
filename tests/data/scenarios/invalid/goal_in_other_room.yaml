# expect: robots[0].goals[0]: (7, 0) is not reachable from the start: it lies in another free region than robots[0].start
format: cmcl-scenario
version: 1
environment: env3
seed: 7
duration_s: 120
robots:
  - name: A
    start: [7, 7, 0]
    goals: [[7, 0]]
