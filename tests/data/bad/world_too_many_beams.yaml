name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  beams: 2000000000
trajectory:
  waypoints: [[3, 2]]
