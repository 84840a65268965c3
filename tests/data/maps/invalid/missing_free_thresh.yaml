# expect: free_thresh: missing required key
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
