# expect: version: expected an integer in [1, 1], got 2
format: cmcl-world
version: 2
extent: [0, 0, 4, 4]
resolution: 0.05
free: []
