# expect: format: expected 'cmcl-world'
format: world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
free: []
