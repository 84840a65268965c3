# expect: duration_s: the event log of this run would take up to
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 3600
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
    lidar: {beams: 100000, rate_hz: 60}
