# expect: robots[0].lidar.beams: repeated key, first given on line
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {beams: 100, beams: 200}
