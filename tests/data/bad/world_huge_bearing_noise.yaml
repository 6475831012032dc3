name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
lidar:
  bearing_noise: 1.2830594139017312e+308
trajectory:
  waypoints: [[3, 2]]
