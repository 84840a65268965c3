# runs: every wall of the map removed from the simulated world
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
world:
  removed:
    - [[-100, -100], [100, -100], [100, 100], [-100, 100]]
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
