# expect: scenarios: expected a list of scenario files
scenarios: a.yaml
