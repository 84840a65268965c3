# expect: free_thresh: expected free_thresh below occupied_thresh
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.5
free_thresh: 0.5
