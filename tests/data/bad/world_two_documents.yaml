name: tiny
map:
  size: [4, 3]
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
...
name: other
seed: 7
