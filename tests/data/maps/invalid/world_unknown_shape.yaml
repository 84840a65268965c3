# expect: shapes[0].type: expected one of wall, rectangle, polygon, circle
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 4], [0, 4]]}
shapes:
  - {type: triangle, points: [[1, 1], [2, 2], [1, 2]]}
