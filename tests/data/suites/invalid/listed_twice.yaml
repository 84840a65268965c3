# expect: scenarios[1]: the file a.yaml is listed twice
scenarios:
  - a.yaml
  - a.yaml
