name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
  max_speed: 1000
trajectory:
  waypoints: [[3, 2]]
