# expect: robots[0].camera.fov_rad: expected a field of view in (0, 2 pi] rad, got 7
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    camera: {fov_rad: 7}
