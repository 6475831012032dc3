# A 21 m x 15 m office for trying `agm explore` on a world it was not tuned on, with the
# obstacles a lidar sees worst: six rooms off a corridor (doors 0.9 m), joined to their
# neighbours by 0.9 m gaps, and 106 table and chair legs 3 to 4 cm thick (40 pieces: tables as
# four legs 0.7 m x 0.6 m apart, chairs as one leg), placed at random (Python's random.seed(11))
# at least 1.2 m apart. No tour. Not in worlds/: nothing in the test suite or the benchmarks
# runs it. bench/README.md ("Exploration") has what the explorer does here.
name: office_legs
map:
  size: [21, 15]
  origin: [0, 0]
obstacles:
  - type: wall
    points: [[0.1, 0.1], [20.9, 0.1], [20.9, 14.9], [0.1, 14.9], [0.1, 0.1]]
    thickness: 0.2
  - type: wall
    points: [[7, 0.2], [7, 2.5]]
    thickness: 0.1
  - type: wall
    points: [[7, 3.4], [7, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[7, 8.5], [7, 11.6]]
    thickness: 0.1
  - type: wall
    points: [[7, 12.5], [7, 14.8]]
    thickness: 0.1
  - type: wall
    points: [[14, 0.2], [14, 2.5]]
    thickness: 0.1
  - type: wall
    points: [[14, 3.4], [14, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[14, 8.5], [14, 11.6]]
    thickness: 0.1
  - type: wall
    points: [[14, 12.5], [14, 14.8]]
    thickness: 0.1
  - type: wall
    points: [[0.2, 6.5], [3.15, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[4.05, 6.5], [7, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[7, 6.5], [10.05, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[10.95, 6.5], [14, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[14, 6.5], [16.95, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[17.849999999999998, 6.5], [20.8, 6.5]]
    thickness: 0.1
  - type: wall
    points: [[0.2, 8.5], [3.15, 8.5]]
    thickness: 0.1
  - type: wall
    points: [[4.05, 8.5], [7, 8.5]]
    thickness: 0.1
  - type: wall
    points: [[7, 8.5], [10.05, 8.5]]
    thickness: 0.1
  - type: wall
    points: [[10.95, 8.5], [14, 8.5]]
    thickness: 0.1
  - type: wall
    points: [[14, 8.5], [16.95, 8.5]]
    thickness: 0.1
  - type: wall
    points: [[17.849999999999998, 8.5], [20.8, 8.5]]
    thickness: 0.1
  - type: circle
    centre: [12.618, 11.009]
    radius: 0.02
  - type: circle
    centre: [12.618, 11.609]
    radius: 0.02
  - type: circle
    centre: [13.318, 11.009]
    radius: 0.02
  - type: circle
    centre: [13.318, 11.609]
    radius: 0.02
  - type: circle
    centre: [16.033, 9.715]
    radius: 0.02
  - type: circle
    centre: [16.033, 10.315]
    radius: 0.02
  - type: circle
    centre: [16.733, 9.715]
    radius: 0.02
  - type: circle
    centre: [16.733, 10.315]
    radius: 0.02
  - type: circle
    centre: [19.662, 13.542]
    radius: 0.015
  - type: circle
    centre: [12.346, 2.747]
    radius: 0.02
  - type: circle
    centre: [12.346, 3.347]
    radius: 0.02
  - type: circle
    centre: [13.046, 2.747]
    radius: 0.02
  - type: circle
    centre: [13.046, 3.347]
    radius: 0.02
  - type: circle
    centre: [10.689, 1.474]
    radius: 0.02
  - type: circle
    centre: [10.689, 2.074]
    radius: 0.02
  - type: circle
    centre: [11.389, 1.474]
    radius: 0.02
  - type: circle
    centre: [11.389, 2.074]
    radius: 0.02
  - type: circle
    centre: [5.247, 1.091]
    radius: 0.02
  - type: circle
    centre: [5.247, 1.691]
    radius: 0.02
  - type: circle
    centre: [5.947, 1.091]
    radius: 0.02
  - type: circle
    centre: [5.947, 1.691]
    radius: 0.02
  - type: circle
    centre: [9.370, 11.952]
    radius: 0.015
  - type: circle
    centre: [6.285, 13.970]
    radius: 0.015
  - type: circle
    centre: [18.853, 11.715]
    radius: 0.02
  - type: circle
    centre: [18.853, 12.315]
    radius: 0.02
  - type: circle
    centre: [19.553, 11.715]
    radius: 0.02
  - type: circle
    centre: [19.553, 12.315]
    radius: 0.02
  - type: circle
    centre: [4.635, 12.534]
    radius: 0.02
  - type: circle
    centre: [4.635, 13.134]
    radius: 0.02
  - type: circle
    centre: [5.335, 12.534]
    radius: 0.02
  - type: circle
    centre: [5.335, 13.134]
    radius: 0.02
  - type: circle
    centre: [15.442, 4.207]
    radius: 0.02
  - type: circle
    centre: [15.442, 4.807]
    radius: 0.02
  - type: circle
    centre: [16.142, 4.207]
    radius: 0.02
  - type: circle
    centre: [16.142, 4.807]
    radius: 0.02
  - type: circle
    centre: [15.053, 2.234]
    radius: 0.02
  - type: circle
    centre: [15.053, 2.834]
    radius: 0.02
  - type: circle
    centre: [15.753, 2.234]
    radius: 0.02
  - type: circle
    centre: [15.753, 2.834]
    radius: 0.02
  - type: circle
    centre: [2.920, 1.779]
    radius: 0.015
  - type: circle
    centre: [9.501, 3.479]
    radius: 0.015
  - type: circle
    centre: [5.044, 4.507]
    radius: 0.015
  - type: circle
    centre: [17.462, 3.439]
    radius: 0.02
  - type: circle
    centre: [17.462, 4.039]
    radius: 0.02
  - type: circle
    centre: [18.162, 3.439]
    radius: 0.02
  - type: circle
    centre: [18.162, 4.039]
    radius: 0.02
  - type: circle
    centre: [2.556, 13.561]
    radius: 0.02
  - type: circle
    centre: [2.556, 14.161]
    radius: 0.02
  - type: circle
    centre: [3.256, 13.561]
    radius: 0.02
  - type: circle
    centre: [3.256, 14.161]
    radius: 0.02
  - type: circle
    centre: [5.557, 10.745]
    radius: 0.02
  - type: circle
    centre: [5.557, 11.345]
    radius: 0.02
  - type: circle
    centre: [6.257, 10.745]
    radius: 0.02
  - type: circle
    centre: [6.257, 11.345]
    radius: 0.02
  - type: circle
    centre: [11.567, 11.965]
    radius: 0.02
  - type: circle
    centre: [11.567, 12.565]
    radius: 0.02
  - type: circle
    centre: [12.267, 11.965]
    radius: 0.02
  - type: circle
    centre: [12.267, 12.565]
    radius: 0.02
  - type: circle
    centre: [4.606, 10.613]
    radius: 0.015
  - type: circle
    centre: [8.658, 2.050]
    radius: 0.02
  - type: circle
    centre: [8.658, 2.650]
    radius: 0.02
  - type: circle
    centre: [9.358, 2.050]
    radius: 0.02
  - type: circle
    centre: [9.358, 2.650]
    radius: 0.02
  - type: circle
    centre: [19.291, 4.099]
    radius: 0.015
  - type: circle
    centre: [11.983, 4.515]
    radius: 0.02
  - type: circle
    centre: [11.983, 5.115]
    radius: 0.02
  - type: circle
    centre: [12.683, 4.515]
    radius: 0.02
  - type: circle
    centre: [12.683, 5.115]
    radius: 0.02
  - type: circle
    centre: [1.799, 2.991]
    radius: 0.02
  - type: circle
    centre: [1.799, 3.591]
    radius: 0.02
  - type: circle
    centre: [2.499, 2.991]
    radius: 0.02
  - type: circle
    centre: [2.499, 3.591]
    radius: 0.02
  - type: circle
    centre: [7.881, 12.582]
    radius: 0.015
  - type: circle
    centre: [1.667, 1.233]
    radius: 0.015
  - type: circle
    centre: [9.812, 10.196]
    radius: 0.02
  - type: circle
    centre: [9.812, 10.796]
    radius: 0.02
  - type: circle
    centre: [10.512, 10.196]
    radius: 0.02
  - type: circle
    centre: [10.512, 10.796]
    radius: 0.02
  - type: circle
    centre: [19.988, 1.978]
    radius: 0.015
  - type: circle
    centre: [15.003, 12.703]
    radius: 0.015
  - type: circle
    centre: [18.385, 5.574]
    radius: 0.015
  - type: circle
    centre: [2.242, 10.453]
    radius: 0.02
  - type: circle
    centre: [2.242, 11.053]
    radius: 0.02
  - type: circle
    centre: [2.942, 10.453]
    radius: 0.02
  - type: circle
    centre: [2.942, 11.053]
    radius: 0.02
  - type: circle
    centre: [1.215, 4.913]
    radius: 0.015
  - type: circle
    centre: [4.849, 3.205]
    radius: 0.015
  - type: circle
    centre: [5.878, 3.483]
    radius: 0.02
  - type: circle
    centre: [5.878, 4.083]
    radius: 0.02
  - type: circle
    centre: [6.578, 3.483]
    radius: 0.02
  - type: circle
    centre: [6.578, 4.083]
    radius: 0.02
  - type: circle
    centre: [17.584, 1.539]
    radius: 0.015
  - type: circle
    centre: [15.689, 0.948]
    radius: 0.02
  - type: circle
    centre: [15.689, 1.548]
    radius: 0.02
  - type: circle
    centre: [16.389, 0.948]
    radius: 0.02
  - type: circle
    centre: [16.389, 1.548]
    radius: 0.02
  - type: circle
    centre: [9.642, 1.321]
    radius: 0.015
  - type: circle
    centre: [18.861, 9.598]
    radius: 0.02
  - type: circle
    centre: [18.861, 10.198]
    radius: 0.02
  - type: circle
    centre: [19.561, 9.598]
    radius: 0.02
  - type: circle
    centre: [19.561, 10.198]
    radius: 0.02
  - type: circle
    centre: [6.175, 5.495]
    radius: 0.015
  - type: circle
    centre: [15.789, 12.975]
    radius: 0.02
  - type: circle
    centre: [15.789, 13.575]
    radius: 0.02
  - type: circle
    centre: [16.489, 12.975]
    radius: 0.02
  - type: circle
    centre: [16.489, 13.575]
    radius: 0.02
robot:
  diameter: 0.42
  max_speed: 0.5
  max_turn_rate: 1.5
  start: [10.5, 7.5, 0.0]
lidar:
  beams: 400
  range_min: 0.15
  range_max: 8.0
  rate: 10
  range_noise: 0.02
  bearing_noise: 0.0017453292519943296
odometry:
  sigma: [0.1, 0.1, 0.02]
  scale: 0.01
seed: 42
