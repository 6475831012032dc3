name: tiny
map:
  size: [4, 3]
obstacles:
  - type: polygon
    points: [[2, 2], [3, 2.8], [3, 2], [2, 2.8]]
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 1]]
