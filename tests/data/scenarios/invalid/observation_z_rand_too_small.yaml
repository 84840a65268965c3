# expect: observation.z_rand: expected 0 or a number in [0.002, 1), got 0.001
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
observation: {z_rand: 0.001}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
