# expect: robots: missing required key
format: cmcl-scenario
version: 1
environment: env1
seed: 7
duration_s: 120
