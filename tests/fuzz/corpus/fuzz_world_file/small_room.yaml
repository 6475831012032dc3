# A small room for tests: four walls, a table, a pillar and an L-shaped cabinet, with a short
# tour round the table. The schema is in README.md.
name: small_room
map:
  size: [8, 6]          # metres, x by y
  origin: [0, 0]        # lower-left corner
obstacles:
  # The outer walls, 0.2 m thick on their centre line, so the inside is [0.2, 7.8] x [0.2, 5.8].
  - type: wall
    points: [[0.1, 0.1], [7.9, 0.1], [7.9, 5.9], [0.1, 5.9], [0.1, 0.1]]
    thickness: 0.2
  - type: box           # The table.
    centre: [4.0, 3.0]
    size: [1.6, 0.8]
    angle: 0.0
  - type: circle        # A pillar.
    centre: [6.2, 4.4]
    radius: 0.3
  - type: polygon       # A cabinet in the north-west corner.
    points: [[0.2, 4.6], [1.6, 4.6], [1.6, 5.0], [0.6, 5.0], [0.6, 5.8], [0.2, 5.8]]
robot:
  diameter: 0.42
  max_speed: 0.5
  max_turn_rate: 1.5
  start: [1.2, 1.2, 0.0]   # x, y, heading (radians)
lidar:
  beams: 400
  range_min: 0.15
  range_max: 8.0
  rate: 10
  range_noise: 0.02
  bearing_noise: 0.0017453292519943296   # 0.2 pi / 360
odometry:
  sigma: [0.1, 0.1, 0.02]  # the paper's Q, per metre travelled
  scale: 0.01             # the default: a hundredth of the paper's sigmas
trajectory:
  waypoints: [[6.5, 1.2], [6.8, 3.0], [4.0, 4.7], [1.2, 3.0], [2.5, 1.5]]
  tolerance: 0.05
  on_blocked: skip
seed: 42
