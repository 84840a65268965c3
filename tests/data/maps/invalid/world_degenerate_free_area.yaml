# expect: free[0].points: degenerate polygon
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [8, 0]]}
