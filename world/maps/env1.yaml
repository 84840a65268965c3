# Environment 1: one 30 x 18 m hall with free-standing walls, solid boxes and triangles, and a grid of posts
format: cmcl-world
version: 1
name: env1
extent: [-16, -16, 16, 16]
resolution: 0.05
free:
  # the hall, up to the centre line of the outer walls
  - {type: polygon, points: [[-14.975, -8.975], [15.025, -8.975], [15.025, 9.025], [-14.975, 9.025]]}
shapes:
  # outer walls
  - {type: wall, points: [[-14.975, -8.975], [15.025, -8.975], [15.025, 9.025], [-14.975, 9.025]], closed: true, thickness: 0.14}
  # free-standing walls, north-west
  - {type: wall, points: [[-14.8, 7.02], [-9.25, 5.0]], thickness: 0.15}
  - {type: wall, points: [[-10.01, 1.1], [-9.0, 6.89]], thickness: 0.15}
  # walls hanging from the north wall
  - {type: wall, points: [[5.99, 3.11], [7.03, 9.025]], thickness: 0.15}
  - {type: wall, points: [[8.875, 9.025], [13.06, 4.84]], thickness: 0.175}
  # wall standing on the south wall
  - {type: wall, points: [[-1.11, -4.79], [3.075, -8.975]], thickness: 0.175}
  # solid boxes (2 x 2 m)
  - {type: rectangle, center: [-4.06, 7.34], size: [2, 2], angle_deg: 20, outline: 0.15, interior: unknown}
  - {type: rectangle, center: [7.7, 0.7], size: [2, 2], angle_deg: 45, outline: 0.15, interior: unknown}
  - {type: rectangle, center: [2.025, 0.025], size: [2, 2], outline: 0.14, interior: unknown}
  - {type: rectangle, center: [-3.975, -3.975], size: [2, 2], outline: 0.14, interior: unknown}
  - {type: rectangle, center: [-7.975, -6.975], size: [2, 2], outline: 0.14, interior: unknown}
  # solid triangles
  - {type: polygon, points: [[1.23, 6.5], [3.025, 7.49], [3.025, 5.51]], outline: 0.15, interior: unknown}
  - {type: polygon, points: [[3.23, -5.5], [5.025, -4.51], [5.025, -6.49]], outline: 0.15, interior: unknown}
  - {type: polygon, points: [[8.135, -4.98], [15.025, -1.005], [15.025, -8.955]], outline: 0.15, interior: unknown}
  # posts, a 3 x 3 grid in the south-west
  - {type: circle, center: [-14.0, -1.825], radius: 0.11}
  - {type: circle, center: [-12.0, -1.825], radius: 0.11}
  - {type: circle, center: [-10.0, -1.825], radius: 0.11}
  - {type: circle, center: [-14.0, -3.825], radius: 0.11}
  - {type: circle, center: [-12.0, -3.825], radius: 0.11}
  - {type: circle, center: [-10.0, -3.825], radius: 0.11}
  - {type: circle, center: [-14.0, -5.825], radius: 0.11}
  - {type: circle, center: [-12.0, -5.825], radius: 0.11}
  - {type: circle, center: [-10.0, -5.825], radius: 0.11}
