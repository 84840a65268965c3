# expect: robots[0].detections: target 'C' is not another robot of the map
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, ground_truth: /A/ground_truth, detections: [{topic: /A/detections, target: C}]}
  - {name: B_2, scan: /B_2/scan, odom: /B_2/odom, ground_truth: /B_2/ground_truth}
