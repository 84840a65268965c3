# expect: expected a YAML map at the top level
- format: cmcl-scenario
- version: 1
