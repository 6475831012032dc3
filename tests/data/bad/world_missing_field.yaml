name: tiny
map:
  size: [4, 3]
trajectory:
  waypoints: [[3, 2]]
