# expect: expected a ROS map_server YAML (key 'image') or a cmcl-world file (key 'format')
name: not a map
size: 3
