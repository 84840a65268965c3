# expect: shapes[0].points: repeated point
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 4], [0, 4]]}
shapes:
  - {type: wall, points: [[1, 1], [1, 1], [2, 2]], thickness: 0.1}
