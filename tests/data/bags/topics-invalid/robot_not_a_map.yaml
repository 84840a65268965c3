# expect: robots[0]: expected a map of the robot's name and topics
robots:
  - A
