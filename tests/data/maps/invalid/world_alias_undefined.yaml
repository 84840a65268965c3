# expect: not valid YAML: the referenced anchor is not defined
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free: *nowhere
