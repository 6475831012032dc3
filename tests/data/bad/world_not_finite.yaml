name: tiny
map:
  size: [4, 3]
obstacles:
  - type: circle
    centre: [2, 2]
    radius: .nan
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
