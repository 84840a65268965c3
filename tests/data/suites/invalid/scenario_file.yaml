# expect: expected an index: a map with a 'scenarios' list of scenario files (this is a scenario file
format: cmcl-scenario
version: 1
robots:
  - name: A
