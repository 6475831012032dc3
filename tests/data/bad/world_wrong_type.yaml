name: tiny
map:
  size: big
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
