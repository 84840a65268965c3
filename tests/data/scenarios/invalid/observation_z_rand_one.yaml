# expect: observation.z_rand: expected 0 or a number in [0.002, 1), got 1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
observation: {z_rand: 1}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
