# expect: shapes[0].colour: unknown key
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 4], [0, 4]]}
shapes:
  - {type: circle, center: [1, 1], radius: 0.2, colour: red}
