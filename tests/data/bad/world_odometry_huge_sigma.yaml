name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
odometry:
  sigma: [0.1, 1e300, 0.02]
trajectory:
  waypoints: [[3, 2]]
