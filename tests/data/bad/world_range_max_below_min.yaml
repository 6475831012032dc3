name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  range_min: 0.5
  range_max: 0.2
trajectory:
  waypoints: [[3, 2]]
