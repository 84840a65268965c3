# expect: robots[0].lidar.fov_rad: give fov_deg or fov_rad, not both
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots:
  - name: A
    start: [-12, 3.5, 0]
    goals: [[10, 3.5]]
    lidar: {fov_deg: 180, fov_rad: 3.14}
