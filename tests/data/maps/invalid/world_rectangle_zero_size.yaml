# expect: shapes[0].size: degenerate rectangle
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 4], [0, 4]]}
shapes:
  - {type: rectangle, center: [1, 1], size: [0, 1]}
