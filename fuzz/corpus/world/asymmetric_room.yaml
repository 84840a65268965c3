# A small asymmetric room for the global-localization tests: no two places look alike.
format: cmcl-world
version: 1
name: asymmetric_room
extent: [-3.5, -2.75, 3.5, 2.75]
resolution: 0.05
free:
  - {type: polygon, points: [[-3, -2.25], [3, -2.25], [3, 2.25], [-3, 2.25]]}
shapes:
  - {type: wall, points: [[-3, -2.25], [3, -2.25], [3, 2.25], [-3, 2.25]], closed: true, thickness: 0.1}
  - {type: wall, points: [[-3, 0.6], [-1.8, 0.6], [-1.8, 1.4]], thickness: 0.1}
  - {type: rectangle, center: [1.5, 1.3], size: [0.9, 0.45], angle_deg: 25, outline: 0.06, interior: unknown}
  - {type: circle, center: [0.3, -1.2], radius: 0.25}
  - {type: polygon, points: [[2.0, -2.25], [3.0, -2.25], [3.0, -1.0]], outline: 0.06, interior: unknown}
  - {type: wall, points: [[-0.6, 2.25], [-0.6, 1.6]], thickness: 0.1}
