# expect: world.objects[0]: a side of 0.002 m, expected every side at least 0.01 m
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
world:
  objects:
    - [[3, 3], [3.002, 3], [3.002, 3.002], [3, 3.002]]
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
