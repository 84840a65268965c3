# expect: particles: 10000000 particles for each of 3 robots need about 6.9 GB
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 20
particles: 10000000
robots:
  - name: A
    start: [-2.615, -2.321, 0.8551]
    goals: [[2.657, 1.349]]
  - name: B
    start: [-1.876, 1.766, 0.8239]
    goals: [[0.018, -0.97]]
  - name: C
    start: [2.165, 0.179, -1.7294]
    goals: [[-1.821, 0.527]]
