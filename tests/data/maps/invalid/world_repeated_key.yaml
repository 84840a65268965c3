# expect: repeated key, first given on line 4
format: cmcl-world
version: 1
resolution: 0.05
extent: [0, 0, 4, 4]
resolution: 0.1
free: []
