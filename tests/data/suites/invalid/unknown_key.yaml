# expect: unknown key
scenarios:
  - a.yaml
extra: 1
