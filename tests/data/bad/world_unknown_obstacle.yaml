name: tiny
map:
  size: [4, 3]
obstacles:
  - type: triangle
    centre: [2, 2]
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
