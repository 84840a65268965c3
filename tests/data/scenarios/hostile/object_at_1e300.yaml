# expect: expected coordinates within +-1e5 m
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
world:
  objects:
    - [[1e300, 3], [1.1e300, 3], [1.1e300, 4]]
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
