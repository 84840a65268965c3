format: cmcl-world
version: 1
name: tiny
extent: [0, 0, 1.2, 0.8]
resolution: 0.1
free:
  - {type: polygon, points: [[0.1, 0.1], [1.1, 0.1], [1.1, 0.7], [0.1, 0.7]]}
shapes:
  - {type: wall, points: [[0.1, 0.1], [1.1, 0.1], [1.1, 0.7], [0.1, 0.7]], closed: true, thickness: 0.1}
  - {type: circle, center: [0.6, 0.4], radius: 0.1}
