# expect: shapes[0].interior: expected one of occupied, unknown, free
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 4], [0, 4]]}
shapes:
  - {type: rectangle, center: [1, 1], size: [1, 1], outline: 0.1, interior: hollow}
