# Environment 3: four closed 6 x 6 m rooms with the same wall layout, told apart only by small boxes
format: cmcl-world
version: 1
name: env3
extent: [-10, -10, 10, 10]
resolution: 0.05
free:
  # the four rooms: a column of three (x 3.025..9.025) and one room to the west of the middle one
  - {type: polygon, points: [[-2.975, -3.475], [3.025, -3.475], [3.025, -9.475], [9.025, -9.475], [9.025, 8.525], [3.025, 8.525], [3.025, 2.525], [-2.975, 2.525]]}
shapes:
  # outer walls
  - {type: wall, points: [[-2.975, -3.475], [3.025, -3.475], [3.025, -9.475], [9.025, -9.475], [9.025, 8.525], [3.025, 8.525], [3.025, 2.525], [-2.975, 2.525]], closed: true, thickness: 0.05}
  # walls between the rooms (no doors)
  - {type: wall, points: [[3.025, 2.525], [9.025, 2.525]], thickness: 0.05}
  - {type: wall, points: [[3.025, -3.475], [9.025, -3.475]], thickness: 0.05}
  - {type: wall, points: [[3.025, -3.475], [3.025, 2.525]], thickness: 0.05}
  # north room (x 3.025..9.025, y 2.525..8.525)
  - {type: wall, points: [[4.525, 2.525], [4.525, 6.425]], thickness: 0.05}
  - {type: wall, points: [[4.025, 6.025], [4.525, 6.025]], thickness: 0.05}
  - {type: wall, points: [[3.025, 4.525], [3.475, 4.525]], thickness: 0.05}
  - {type: rectangle, center: [8.15, 5.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [7.15, 4.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  # middle room (x 3.025..9.025, y -3.475..2.525)
  - {type: wall, points: [[4.525, -3.475], [4.525, 0.425]], thickness: 0.05}
  - {type: wall, points: [[4.025, 0.025], [4.525, 0.025]], thickness: 0.05}
  - {type: wall, points: [[3.025, -1.475], [3.475, -1.475]], thickness: 0.05}
  - {type: rectangle, center: [5.15, -3.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [8.15, -3.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  # south room (x 3.025..9.025, y -9.475..-3.475)
  - {type: wall, points: [[4.525, -9.475], [4.525, -5.575]], thickness: 0.05}
  - {type: wall, points: [[4.025, -5.975], [4.525, -5.975]], thickness: 0.05}
  - {type: wall, points: [[3.025, -7.475], [3.475, -7.475]], thickness: 0.05}
  - {type: rectangle, center: [5.15, -9.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [8.15, -9.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  # west room (x -2.975..3.025, y -3.475..2.525)
  - {type: wall, points: [[-1.475, -3.475], [-1.475, 0.425]], thickness: 0.05}
  - {type: rectangle, center: [-2.825, 0.0], size: [0.3, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [-2.825, -3.0], size: [0.3, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [-1.675, -1.5], size: [0.3, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [1.15, -2.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [2.15, -1.0], size: [0.35, 0.35], outline: 0.05, interior: unknown}
