# expect: resolution: the extent at this resolution is 4.29497e+09 x 1 cells, more than the limit
format: cmcl-world
version: 1
extent: [0, 0, 4294967294.5, 1]
resolution: 1
free: []
