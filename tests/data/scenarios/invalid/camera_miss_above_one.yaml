# expect: robots[0].camera.miss_probability: expected a number in [0, 1], got 2
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    camera: {miss_probability: 2}
