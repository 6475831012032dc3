name: tiny
map:
  size: [4, 3]
obstacles:
  - {type: box, centre: [3, 1], size: [1e-30, 1]}
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[2, 2]]
