# A 20 m x 15 m flat for trying `agm explore` on a world it was not tuned on: five rooms off a
# corridor about 1.4 m wide, doors 0.85 m between wall ends (walls 0.12 m thick and extending half that
# past their ends: 0.73 m clear), furniture, no tour. Not in worlds/: nothing in the test suite or
# the benchmarks runs it. bench/README.md ("Exploration") has what the explorer does here.
name: apartment_doors_073
map:
  size: [20, 15]
  origin: [0, 0]
obstacles:
  - {type: wall, thickness: 0.15, points: [[0.2, 0.2], [19.8, 0.2], [19.8, 14.8], [0.2, 14.8], [0.2, 0.2]]}
  # A corridor along y = 6.5 .. 8, rooms north and south.
  - {type: wall, thickness: 0.12, points: [[0.2, 6.5], [3.0, 6.5]]}
  - {type: wall, thickness: 0.12, points: [[3.85, 6.5], [8.0, 6.5]]}
  - {type: wall, thickness: 0.12, points: [[8.85, 6.5], [14.0, 6.5]]}
  - {type: wall, thickness: 0.12, points: [[14.85, 6.5], [19.8, 6.5]]}
  - {type: wall, thickness: 0.12, points: [[0.2, 8.0], [5.0, 8.0]]}
  - {type: wall, thickness: 0.12, points: [[5.85, 8.0], [12.0, 8.0]]}
  - {type: wall, thickness: 0.12, points: [[12.85, 8.0], [16.5, 8.0]]}
  # Room dividers.
  - {type: wall, thickness: 0.12, points: [[6.0, 0.2], [6.0, 6.5]]}
  - {type: wall, thickness: 0.12, points: [[12.0, 0.2], [12.0, 6.5]]}
  - {type: wall, thickness: 0.12, points: [[9.0, 8.0], [9.0, 14.8]]}
  # Furniture.
  - {type: box, centre: [2.0, 2.0], size: [1.6, 0.8]}
  - {type: box, centre: [9.0, 3.0], size: [1.2, 1.2], angle: 0.4}
  - {type: circle, centre: [15.0, 3.5], radius: 0.5}
  - {type: box, centre: [4.0, 12.0], size: [2.0, 1.0]}
  - {type: circle, centre: [14.0, 11.5], radius: 0.35}
  - {type: box, centre: [18.0, 12.5], size: [1.0, 2.0]}
robot:
  start: [1.5, 7.25, 0.0]
seed: 5
