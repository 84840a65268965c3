# expect: robots[0].scan: no topic /A/laser in
robots:
  - {name: A, scan: /A/laser, odom: /A/odom, ground_truth: /A/ground_truth}
