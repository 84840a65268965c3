# Two 3 x 4 m rooms joined by a 1.5 m door in the wall between them; a map of the scenario tests' own
format: cmcl-world
version: 1
name: two_rooms
extent: [-0.5, -0.5, 6.5, 4.5]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [6, 0], [6, 4], [0, 4]]}
shapes:
  - {type: wall, points: [[0, 0], [6, 0], [6, 4], [0, 4]], closed: true, thickness: 0.1}
  - {type: wall, points: [[3, 0], [3, 2.5]], thickness: 0.1}
