# Two robots facing each other on the small two-room map
format: cmcl-scenario
version: 1
name: fuzz_two_robots
environment: maps/two_rooms.yaml
seed: 7
duration_s: 2
steps_per_second: 10
particles: 64
robots:
  - name: A
    start: [0.6, 2, 0]
    goals: [[1.6, 2]]
    filter: tracking
    lidar: {beams: 16, rate_hz: 5}
    camera: {rate_hz: 5}
  - name: B
    start: [2.4, 2, 3.14]
    goals: [[2.2, 1]]
    filter: delocalized
    lidar: {beams: 16, rate_hz: 5}
    camera: {enabled: false, rate_hz: 5}
