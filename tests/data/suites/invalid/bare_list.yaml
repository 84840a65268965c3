# expect: expected a YAML map at the top level
- a.yaml
