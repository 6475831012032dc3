name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  rate: 10
physics_rate: 15
trajectory:
  waypoints: [[3, 2]]
