# A 40 m x 30 m warehouse: ten double rows of racks (1 m deep, 2.2 m aisles) split by a
# cross aisle with pillars, and pallets and a forklift by the east wall. The tour snakes up
# and down all eleven aisles. Schema: README.md.
name: warehouse
map:
  size: [40, 30]
  origin: [0, 0]
obstacles:
  - {type: wall, thickness: 0.2, points: [[0.1, 0.1], [39.9, 0.1], [39.9, 29.9], [0.1, 29.9], [0.1, 0.1]]}
  # Rack rows: the south half y = 3 ... 13 and the north half y = 16 ... 26.
  - {type: box, centre: [5, 8], size: [1.0, 10]}
  - {type: box, centre: [5, 21], size: [1.0, 10]}
  - {type: box, centre: [8.2, 8], size: [1.0, 10]}
  - {type: box, centre: [8.2, 21], size: [1.0, 10]}
  - {type: box, centre: [11.4, 8], size: [1.0, 10]}
  - {type: box, centre: [11.4, 21], size: [1.0, 10]}
  - {type: box, centre: [14.6, 8], size: [1.0, 10]}
  - {type: box, centre: [14.6, 21], size: [1.0, 10]}
  - {type: box, centre: [17.8, 8], size: [1.0, 10]}
  - {type: box, centre: [17.8, 21], size: [1.0, 10]}
  - {type: box, centre: [21, 8], size: [1.0, 10]}
  - {type: box, centre: [21, 21], size: [1.0, 10]}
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
  - {type: box, centre: [38.5, 24], size: [1.2, 1.2]}
  - {type: polygon, points: [[37.2, 14], [38.8, 14], [38.8, 15.2], [38.2, 15.2], [38.2, 16.4], [37.2, 16.4]]}
  # An office cabin in the south-west corner.
  - {type: wall, thickness: 0.1, points: [[0.2, 2.4], [2.4, 2.4], [2.4, 0.2]]}
robot:
  start: [3.4, 1.5, 1.5707963267948966]
trajectory:
  waypoints:
    - [3.4, 28.3]
    - [6.6, 28.3]
    - [6.6, 1.5]
    - [9.8, 1.5]
    - [9.8, 28.3]
    - [13, 28.3]
    - [13, 1.5]
    - [16.2, 1.5]
    - [16.2, 28.3]
    - [19.4, 28.3]
    - [19.4, 1.5]
    - [22.6, 1.5]
    - [22.6, 28.3]
    - [25.8, 28.3]
    - [25.8, 1.5]
    - [29, 1.5]
    - [29, 28.3]
    - [32.2, 28.3]
    - [32.2, 1.5]
    - [35.4, 1.5]
    - [35.4, 28.3]
seed: 11
