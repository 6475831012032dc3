name: tiny
image: ros_negative_resolution.yaml
robot:
  start: [1, 1, 0]
trajectory:
  waypoints: [[3, 2]]
