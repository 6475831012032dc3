name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  range_noise: 4.7e303
trajectory:
  waypoints: [[3, 2]]
