# Environment 2: an office floor, rooms and corridors with open doors, partly on a grid turned by 20 degrees
format: cmcl-world
version: 1
name: env2
extent: [-16, -16, 16, 16]
resolution: 0.05
free:
  # the floor, up to the centre line of the outer walls
  - {type: polygon, points: [[-14.975, 15.025], [5.02, 15.025], [12.34, -5.075], [-14.975, -15.02]]}
shapes:
  # outer walls (the east wall runs on a little past the south-east corner; the west wall is thicker at the north-west room)
  - {type: wall, points: [[-14.975, 15.025], [5.02, 15.025], [12.34, -5.075], [-14.975, -15.02]], closed: true, thickness: 0.15}
  - {type: wall, points: [[12.34, -5.075], [12.375, -5.17]], thickness: 0.15}
  - {type: wall, points: [[-15.0, 15.0], [-15.0, 12.15]], thickness: 0.2}
  # north-west rooms, doors on their south side
  - {type: wall, points: [[-14.975, 12.125], [-14.625, 12.125]], thickness: 0.15}
  - {type: wall, points: [[-13.425, 12.125], [-9.625, 12.125]], thickness: 0.15}
  - {type: wall, points: [[-10.05, 15.025], [-10.05, 12.125]], thickness: 0.2}
  - {type: wall, points: [[-8.425, 12.125], [-5.075, 12.125], [-5.075, 15.025]], thickness: 0.15}
  # west rooms, doors on their east side
  - {type: wall, points: [[-14.975, 9.875], [-10.625, 9.875], [-10.625, 9.475]], thickness: 0.15}
  - {type: wall, points: [[-10.625, 8.325], [-10.625, 5.475]], thickness: 0.15}
  - {type: wall, points: [[-14.975, 5.925], [-10.625, 5.925]], thickness: 0.25}
  - {type: wall, points: [[-10.625, 4.325], [-10.625, 1.475]], thickness: 0.15}
  - {type: wall, points: [[-14.975, 1.925], [-10.625, 1.925]], thickness: 0.25}
  - {type: wall, points: [[-10.625, 0.325], [-10.625, -2.525]], thickness: 0.15}
  - {type: wall, points: [[-14.975, -2.075], [-10.625, -2.075]], thickness: 0.25}
  - {type: wall, points: [[-14.975, -6.025], [-10.625, -6.025], [-10.625, -3.675]], thickness: 0.15}
  # central block (solid), with a wall running on from its south-west corner
  - {type: polygon, points: [[-8.845, 9.875], [-4.97, 9.875], [-0.185, -3.275], [-6.735, -5.66], [-8.745, -0.14], [-5.135, 1.175], [-6.32, 4.435], [-6.8, 4.26]], outline: 0.15, interior: unknown}
  - {type: wall, points: [[-8.55, -6.32], [-6.735, -5.66]], thickness: 0.15}
  # east rooms, doors on their west side
  - {type: wall, points: [[-2.315, 8.9], [-2.61, 9.715], [5.835, 12.79]], thickness: 0.15}
  - {type: wall, points: [[-1.745, 7.345], [-0.095, 2.8]], thickness: 0.15}
  - {type: wall, points: [[-0.38, 3.59], [8.065, 6.665]], thickness: 0.15}
  - {type: wall, points: [[0.475, 1.235], [1.85, -2.535], [10.295, 0.54]], thickness: 0.15}
  # south rooms, west to east, doors on their north side
  - {type: wall, points: [[-6.65, -7.88], [-4.4, -7.06]], thickness: 0.15}
  - {type: wall, points: [[-6.65, -7.88], [-5.33, -11.51]], thickness: 0.15}
  - {type: wall, points: [[-3.345, -6.675], [-0.655, -5.7]], thickness: 0.15}
  - {type: wall, points: [[-2.94, -6.53], [-1.62, -10.155]], thickness: 0.25}
  - {type: wall, points: [[0.4, -5.315], [3.1, -4.33]], thickness: 0.15}
  - {type: wall, points: [[0.82, -5.16], [2.14, -8.79]], thickness: 0.25}
  - {type: wall, points: [[4.155, -3.945], [6.845, -2.97]], thickness: 0.15}
  - {type: wall, points: [[4.58, -3.795], [5.9, -7.42]], thickness: 0.25}
  - {type: wall, points: [[7.895, -2.585], [9.565, -1.975]], thickness: 0.15}
  - {type: wall, points: [[8.295, -2.44], [9.615, -6.07]], thickness: 0.15}
  - {type: wall, points: [[10.62, -1.595], [11.02, -1.45]], thickness: 0.15}
