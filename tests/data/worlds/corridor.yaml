# A straight corridor 16 m long and 1.2 m wide, for traffic tests: two robots pass only side by side.
format: cmcl-world
version: 1
name: corridor
extent: [-8.5, -1.0, 8.5, 1.0]
resolution: 0.05
free:
  - {type: polygon, points: [[-8, -0.6], [8, -0.6], [8, 0.6], [-8, 0.6]]}
shapes:
  - {type: wall, points: [[-8, -0.6], [8, -0.6], [8, 0.6], [-8, 0.6]], closed: true, thickness: 0.1}
