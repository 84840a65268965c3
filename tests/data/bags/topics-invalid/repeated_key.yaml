# expect: robots[0].scan: repeated key, first given on line 3
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, scan: /A/odom}
