# expect: scenarios[0]: expected the path of a scenario file
scenarios:
  - [a.yaml]
