# expect: robots[0].camera.sigma_bearing_rad: expected a number >= 0, got -0.03
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    camera: {sigma_bearing_rad: -0.03}
