# expect: robots[0].lidar.rate_hz: the default 6 Hz does not divide steps_per_second (50)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
steps_per_second: 50
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    camera: {rate_hz: 10}
