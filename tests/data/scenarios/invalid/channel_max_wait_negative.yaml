# expect: channel.max_wait_s: expected a number >= 0, got -0.5
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 10
channel: {bandwidth_bps: 20000, max_wait_s: -0.5}
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
