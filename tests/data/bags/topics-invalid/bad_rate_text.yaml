# expect: steps_per_second: 'fast', expected a multiple of 10 in [10, 1000]
steps_per_second: fast
robots:
  - {name: A, scan: /A/scan, odom: /A/odom, ground_truth: /A/ground_truth}
