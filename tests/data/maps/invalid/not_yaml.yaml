# expect: not valid YAML
image: [map.pgm
resolution: 0.05
