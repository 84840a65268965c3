# expect: not_yaml.yaml:4: not valid YAML: end of map flow not found
robots: [
  {name: A
