image: map.pgm
resolution: 0.25
origin: [-0.5, -0.5, 0]
occupied_thresh: 0.65
free_thresh: 0.25
mode: raw
#--image--
P2
4 3
255
0 0 0 0
0 254 128 0
0 0 0 0
