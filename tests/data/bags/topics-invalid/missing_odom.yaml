# expect: robots[0].odom: missing, expected a topic name
robots:
  - {name: A, scan: /A/scan, ground_truth: /A/ground_truth}
