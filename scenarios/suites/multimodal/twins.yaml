# Twins: a 14 x 8 m hall that looks the same turned by 180 degrees about its centre, but for one
# small box in the north-east. A robot that does not see that box cannot tell a pose from its twin
# (the pose turned about the centre): its belief keeps two modes.
format: cmcl-world
version: 1
name: twins
extent: [-8, -5, 8, 5]
resolution: 0.05
free:
  - {type: polygon, points: [[-7, -4], [7, -4], [7, 4], [-7, 4]]}
shapes:
  - {type: wall, points: [[-7, -4], [7, -4], [7, 4], [-7, 4]], closed: true, thickness: 0.1}
  # each shape below has its twin turned by 180 degrees
  - {type: wall, points: [[-3.5, -4], [-3.5, 1.0]], thickness: 0.1}
  - {type: wall, points: [[3.5, 4], [3.5, -1.0]], thickness: 0.1}
  - {type: wall, points: [[-7, 1.5], [-5.0, 1.5]], thickness: 0.1}
  - {type: wall, points: [[7, -1.5], [5.0, -1.5]], thickness: 0.1}
  - {type: rectangle, center: [-1.0, 2.0], size: [1.2, 0.6], outline: 0.05, interior: unknown}
  - {type: rectangle, center: [1.0, -2.0], size: [1.2, 0.6], outline: 0.05, interior: unknown}
  - {type: wall, points: [[0, 4], [0, 2.8]], thickness: 0.1}
  - {type: wall, points: [[0, -4], [0, -2.8]], thickness: 0.1}
  - {type: rectangle, center: [0, 0], size: [0.6, 0.6], outline: 0.05, interior: unknown}
  # the one feature without a twin
  - {type: rectangle, center: [5.5, 2.8], size: [0.35, 0.35], outline: 0.05, interior: unknown}
