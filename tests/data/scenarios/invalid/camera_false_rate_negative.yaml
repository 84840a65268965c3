# expect: robots[0].camera.false_detection_rate_hz: expected a number >= 0, got -1
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    camera: {false_detection_rate_hz: -1}
