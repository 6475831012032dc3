name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  range_min: 0
  range_max: 1e-310
trajectory:
  waypoints: [[3, 2]]
