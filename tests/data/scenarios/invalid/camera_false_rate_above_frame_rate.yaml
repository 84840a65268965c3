# expect: robots[0].camera.false_detection_rate_hz: 6 Hz is above camera.rate_hz (5 Hz)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    camera: {false_detection_rate_hz: 6}
