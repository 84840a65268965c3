# expect: channel.bandwidth_bps: expected 0 (unlimited) or a number in [1, 1e12] bit/s
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
channel:
  bandwidth_bps: 1e-300
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
