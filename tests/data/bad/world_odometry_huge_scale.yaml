name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
odometry:
  scale: 1e300
trajectory:
  waypoints: [[3, 2]]
