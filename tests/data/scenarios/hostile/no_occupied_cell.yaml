# runs: a ROS map without an occupied cell, its border unknown
format: cmcl-scenario
version: 1
environment: maps/open_field.yaml
seed: 0
duration_s: 20
robots:
  - name: solo
    start: [2, 2, 0]
    goals: [[4, 4]]
