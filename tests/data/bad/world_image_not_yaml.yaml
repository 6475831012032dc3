name: tiny
image: ros_map_ok.pgm
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
