# expect: YAML anchors (&name) are not accepted
format: cmcl-world
version: 1
extent: &e [0, 0, 4, 4]
resolution: 0.05
free: []
shapes: *e
