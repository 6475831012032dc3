name: tiny
map:
  size: [4, 3]
obstacles:
  - type: box
    centre: [1, 1]
    size: [0.6, 0.6]
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
