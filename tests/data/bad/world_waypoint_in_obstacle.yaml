name: tiny
map:
  size: [4, 3]
obstacles:
  - type: circle
    centre: [3, 2]
    radius: 0.4
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[2, 1], [3, 2]]
