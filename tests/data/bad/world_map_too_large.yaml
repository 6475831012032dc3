name: tiny
map:
  size: [1e9, 3]
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
