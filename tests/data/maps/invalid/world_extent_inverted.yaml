# expect: extent: expected [xmin, ymin, xmax, ymax]
format: cmcl-world
version: 1
extent: [4, 0, 0, 4]
resolution: 0.05
free: []
