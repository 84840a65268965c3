# expect: robots[0].groundtruth: unknown key, expected one of: name, scan, odom, ground_truth, filter, start, detections
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, groundtruth: /A/ground_truth}
