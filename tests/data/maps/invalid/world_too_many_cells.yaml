# expect: resolution: the extent at this resolution is 300000 x 300000 cells, more than the limit of 2^28 = 268435456 cells
format: cmcl-world
version: 1
extent: [0, 0, 30, 30]
resolution: 0.0001
free: []
