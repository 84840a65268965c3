# expect: free: missing required key
format: cmcl-world
version: 1
extent: [0, 0, 4, 4]
resolution: 0.05
