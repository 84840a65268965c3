# expect: steps_per_second: expected a multiple of 10 (the metrics sample every robot at 10 Hz), got 5
format: cmcl-scenario
version: 1
environment: env1
seed: 1
duration_s: 10
steps_per_second: 5
robots:
  - name: A
    start: [-12.0, 3.5, 0.0]
    goals: [[-10.0, 3.5]]
    lidar: {rate_hz: 5}
