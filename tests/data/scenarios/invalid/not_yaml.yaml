# expect: not valid YAML
format: cmcl-scenario
robots: [{name: A, start: [0, 0, 0]
