# expect: robots[0].scan: topic /A/odom has messages of type 'nav_msgs/msg/Odometry', expected sensor_msgs/msg/LaserScan
robots:
  - {name: A, scan: /A/odom, odom: /A/odom, ground_truth: /A/ground_truth}
