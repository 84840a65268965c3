# expect: robots: expected at least one robot
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
robots: []
