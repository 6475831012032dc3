name: tiny
image: no_such_map.yaml
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
