name: tiny
map:
  size: [4, 3]
robot:
  diameter: 1e-30
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
