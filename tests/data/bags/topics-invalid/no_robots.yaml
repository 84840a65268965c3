# expect: robots: missing, expected a list of robots
steps_per_second: 60
