# expect: shapes[0].points: degenerate polygon: its edges cross
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 4], [0, 4]]}
shapes:
  - {type: polygon, points: [[1, 1], [3, 3], [3, 1], [1, 3]]}
