name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  mounting: [1e30, 0, 0]
trajectory:
  waypoints: [[3, 2]]
