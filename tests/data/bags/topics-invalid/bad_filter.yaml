# expect: robots[0].filter: 'delocalized', expected global or tracking
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, ground_truth: /A/ground_truth, filter: delocalized}
