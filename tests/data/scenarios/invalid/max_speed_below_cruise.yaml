# expect: robots[0].body.max_speed_mps: 0.3 m/s is below drive.cruise_speed_mps (0.4 m/s)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    body: {max_speed_mps: 0.3}
