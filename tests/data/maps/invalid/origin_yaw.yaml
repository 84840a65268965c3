# expect: origin: a rotated map
image: map.pgm
resolution: 0.05
origin: [-1, -2, 0.5]
occupied_thresh: 0.65
free_thresh: 0.196
