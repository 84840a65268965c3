# expect: not_yaml.yaml:4: end of map flow not found
robots: [
  {name: A
