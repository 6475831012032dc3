name: tiny
map:
  size: [4, 3]
obstacles:
  - type: wall
    points: [[0.5, 2.5], [2, 2.5], [2, 2.5]]
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 1]]
