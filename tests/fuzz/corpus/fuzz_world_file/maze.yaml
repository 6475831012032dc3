# A 16 m x 16 m maze of 2 m cells (8 x 8) with 0.1 m walls: a perfect maze (one way between
# any two cells), made once with a recursive backtracker. The tour walks the depth-first
# search that built it, backing out of every dead end, so it visits every cell. Schema:
# README.md.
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
  - {type: wall, thickness: 0.1, points: [[10.5, 10.5], [14.5, 10.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 12.5], [6.5, 12.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 12.5], [16.5, 12.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 14.5], [6.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[8.5, 14.5], [10.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[12.5, 14.5], [14.5, 14.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 16.5], [16.5, 16.5]]}
  - {type: wall, thickness: 0.1, points: [[0.5, 0.5], [0.5, 16.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 0.5], [2.5, 2.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 4.5], [2.5, 8.5]]}
  - {type: wall, thickness: 0.1, points: [[2.5, 10.5], [2.5, 12.5]]}
  - {type: wall, thickness: 0.1, points: [[4.5, 2.5], [4.5, 6.5]]}
  - {type: wall, thickness: 0.1, points: [[6.5, 0.5], [6.5, 2.5]]}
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
    - [5.5, 1.5]
    - [5.5, 5.5]
    - [5.5, 3.5]
    - [13.5, 3.5]
seed: 7
