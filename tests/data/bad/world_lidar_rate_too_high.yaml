name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  rate: 1e5
trajectory:
  waypoints: [[3, 2]]
physics_rate: 1e5
