# expect: robots[1].scan: topic /A/scan is given twice
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, ground_truth: /A/ground_truth}
  - {name: B_2, scan: /A/scan, odom: /B_2/odom, ground_truth: /B_2/ground_truth}
