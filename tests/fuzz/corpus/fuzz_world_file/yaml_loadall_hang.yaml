# A 16 m x 16 m maze of 2 m cells (8 x 8) with 0.1 m walls: a perfect maze (one way between
# any two cells), made once with a recursive backtracker. The tour walks the depth-first
# search that built it, backing out of every dead end, so it visits every cell. Schema:
, README.md.
name: maze
map:
  size: [17, 17]
  origin: [0, 0]
obstacles:
  - {type: wall, thickness: 0.1, points: [[0.5, 0.5], [16.5, 0.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 2.5], [4.5, 2.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 2.5], [14.5, 2.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 4.5], [2.5, 4.5]]}
  - {type: wall, thickness: 0.1, points: [[6.5, 4.5], [14.5, 4.5]]}
  - {type: wall, thickness: 0.1, points: [[4.5, 6.5], [6.5, 6.5]]}
  - {type: wall, thickness: 0.1, points: [[12.5, 6.5], [14.5, 6.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 8.5], [12.5, 8.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 10.5], [8.5, 10.5]]}
  - {type: wall, thickness: 0.1, points: [[10.5, 10.5], [14.5, 10.5????????????????????????????????]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 12.5], [6.5, 12.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 12.5], [16.5, 12.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 14.5], [6.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 14.5], [10.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[12.5, 14.5], [14.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 16.5], [16.5, 16.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 0.# A 40 m x 30 m warehouse: ten double rows of racks (1 m deep, 2.2 m aisles) split by a
# cross aisle with pillars, and pallets and a forklift by the east wall. The tour snakes up
# and down all eleven aisles. Schema: README.md.
name: warehouse
map:
  size: [40, 30]
  origin: [0, 0]
obstacles:
  - {type: wall, thickness: 0.2, points: [[0.1, 0.1], [39.9, 0.1], [39.9, 29.9], [0.1, 2.1, 0.1]]}
  # Rack rows: the south half y = 3 ... 13 and the north half y = 16 ... 26.
  - {type: box, centre: [5, 8], size: [1.0, 10]}
  - {type: box, centre: [11.4, 21], size: [1.0, 10]}
  - {type: box, centre: [14.6, 8], size: [1.0, 10]}
  - {type: box, centre: [14.6, 21], size: [1.0, 10]}
  - {type: box, centre: [17.8, 8], size: [1.0, 10]}
  - {type: box, centre: [17.8, 21], size: [1.0, 10]}
  - {type: box, centre: [21, 8], size: [1.0, 10]}
  - {type5], [0.5, 16.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 0.5], [2.5, 2.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 4.5], [2.5, 8.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 10.5], [2.5, 12.5]]}
  - {type: wall, thickness: 0.1, points: [[4.5, 2.5], [4.5, 6.5]]}
  - {type: wall, thicknets: 0.1, points: [[6.5, 0.5], [6.5, 2.5]]}
  - {type: wall, thickness: 0.1, points: [[6.5, 4.5], [6.5, 6.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 6.5], [8.5, 8.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 10.5], [8.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[10.5, 4.5], [10.5, 6.5]]}
  - {type: wall, thickness: 0.1, points: [[12.5, 6.5], [12.5, 8.5]]}
  - {type: wall, thickness: 0.1, points: [[12.5, 14.5], [12.5, 16.5]]}
  - {type: wall, thickness: 0.1, points: [[14.5, 2.5], [14.5, 4.5]]}
  - {type: wall, thickness: 0.1, points: [[14.5, 6.5], [14.5, 10.5]]}
  - {type: wall, thickness: 0.1, points: [[16.5, 0.5], [16.5, 16.5]]}
robot:
  start: [1.5, 1.5, 0.0]
trajectory:
  waypoints:
    - [1.5, 3.5]
    - [3.5, 3.5]
    - [3.5, 7.5]
    - [7.5, 7.5]
    - [7.5, 5.5]
    - [9.5, 5.5]
    - [9.5, 7.5]
    - [11.5, 7.5]
    - [11.5, 5.5]
    - [15.5, 5.5]
    - [15.5, 11.5]
    - [9.5, 11.5]
    - [9.5, 9.5]
    - [1.5, 9.5]
    - [1.5, 13.5]
    - [7.5, 13.5]
    - [7.5, 11.5]
    - [3.5, 11.5]
    - [7.5, 11.5]
    - [7.5, 15.5]
    - [11.5, 15.5]
    - [11.5, 13.5]
    - [15.5, 13.5]
    - [15.5, 15.5]
    - [13.5, 15.5]
    - [15.5, 15.5]
    - [15.5, 13.5]
    - [9.5, 13.5]
    - [11.5, 13.5]
    - [11.5, 15.5]
    - [1.5, 15.5]
    - [7.5, 15.5]
    - [7.5, 13.5]
    - [1.5, 13.5]
    - [1.5, 5.5]
    - [1.5, 9.5]
    - [13.5, 9.5]
    - [13.5, 7.5]
    - [13.5, 9.5]
    - [9.5, 9.5]
    - [9.5, 11.5]
    - [15.5, 11.5]
    - [15.5, 1.5]
    - [7.5, 1.5]
    - [7.5, 3.5]
    - [5.5, 3.5]
    - [5.5, 1.5]
    - [3.5, 1.5]
    - [5.5: box, centre: [21, 21], size: [1.0, 10]}
  - {type: box, centre: [24.2, 8], size: [1.0, 10]}
  - {type: box, centre: [24.2, 21], size: [1.0, 10]}
  - {type: box, centre: [27.4, 8], size: [1.0, 10]}
  - {type: box, centre: [27.4, 21], size: [1.0, 10]}
  - {type: box, centre: [30.6, 8], size: [1.0, 10]}
  - {type: box, centre: [30.6, 21], size: [1.0, 10]}
  - {type: box, centre: [33.8, 8], size: [1.0, 10]}
  - {type: box, centre: [33.8, 21], size: [1.0, 10]}
  # Pillars in the cross aisle, in line with the racks.
  - {type: circle, centre: [8.2, 14.5], radius: 0.3}
  - {type: circle, centre: [17.8, 14.5], radius: 0.3}
  - {type: circle, centre: [27.4, 14.5], radius: 0.3}
  # Pallets along the east wall, one of them askew, and a forklift.
  - {type: box, centre: [38.5, 6], size: [1.2, 1.2]}
  - {type: box, centre: [38.5, 10], size: [1.2, 1.2], angle: 0.5}
  - {type: box, centre: [38.5, 20], size: [1.2, 1.2]}
  - {type: box, centre: [38.5, 24], size: [1., 1.5]
    - [5.5, 5.5]
    - [5.5, 3.5]
    - [13.5, 3.5]
seed:2, 1.2]}
  - {type: polygon, points: [[37.2, 14], [38.8, 14], [38.8, 15.2], [38.2, 15.2], [38.2, 16.4], [37.2, 16.4]]}
  # An office cabin in the south-west corner.
  - {type: wall, thickness: 0.1, points: [[0.2 7, 2.4], [2.4, 2.4], [2.4, 0.2]]}
robot:
  start: [3.4, 1.5, 1.5707963267948966]
tr
ajectory:
 