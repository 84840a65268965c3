# expect: steps_per_second: '25', expected a multiple of 10 in [10, 1000]
steps_per_second: 25
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, ground_truth: /A/ground_truth}
