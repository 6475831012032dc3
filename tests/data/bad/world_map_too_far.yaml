name: tiny
map:
  size: [4, 3]
  origin: [1e6, 0]
robot:
  start: [1000001, 1, 0]
trajectory:
  waypoints: [[1000003, 2]]
