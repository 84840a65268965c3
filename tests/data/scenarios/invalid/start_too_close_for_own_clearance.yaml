# expect: robots[1].start: (-12, -8.3) is closer than drive.clearance_m (0.7 m)
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
  - name: B
    start: [-12, -8.3, 0]
    goals: [[10, 3.5]]
    drive: {clearance_m: 0.7}
