# A 50 m x 50 m office floor in the spirit of Figure 4 of the paper: a large open hall with
# circular pillars (south-west), a store packed with rack rows (south-east), a corridor loop
# round two meeting rooms, five offices along the north wall, two rooms in the west wing and
# a lab in the east wing. Obstacles are spread unevenly: the hall is almost empty, the store
# is full. The tour visits every room, so a mapper sees the whole floor. Schema: README.md.
name: office50
map:
  size: [50, 50]
  origin: [0, 0]
obstacles:
  # Outer walls: 0.2 m thick, the inside is [0.2, 49.8]^2.
  - {type: wall, thickness: 0.2, points: [[0.1, 0.1], [49.9, 0.1], [49.9, 49.9], [0.1, 49.9], [0.1, 0.1]]}

  # The wall along y = 25 between the hall and store (south) and the corridor loop (north),
  # with two 3 m openings into the hall and a door into the store. Inner walls are 0.15 m.
  - {type: wall, thickness: 0.15, points: [[0.2, 25], [10, 25]]}
  - {type: wall, thickness: 0.15, points: [[13, 25], [19, 25]]}
  - {type: wall, thickness: 0.15, points: [[22, 25], [36, 25]]}
  - {type: wall, thickness: 0.15, points: [[37.5, 25], [49.8, 25]]}
  # Hall | store, with a 2 m door at y = 10 ... 12.
  - {type: wall, thickness: 0.15, points: [[30, 0.2], [30, 10]]}
  - {type: wall, thickness: 0.15, points: [[30, 12], [30, 25]]}

  # The corridor loop is 2.6 m wide between the outer ring x = 7.4 ... 42.6, y = 25 ... 42 and
  # the central block x = 10 ... 40, y = 27.6 ... 39.4.
  # West ring wall, the west wing's east wall: doors into west rooms 1 and 2.
  - {type: wall, thickness: 0.15, points: [[7.4, 25], [7.4, 31]]}
  - {type: wall, thickness: 0.15, points: [[7.4, 32.4], [7.4, 39.6]]}
  - {type: wall, thickness: 0.15, points: [[7.4, 41], [7.4, 49.8]]}
  # Between west rooms 1 and 2.
  - {type: wall, thickness: 0.15, points: [[0.2, 37], [7.4, 37]]}
  # North ring wall, the offices' south wall: one 1.2 m door an office.
  - {type: wall, thickness: 0.15, points: [[7.4, 42], [10.3, 42]]}
  - {type: wall, thickness: 0.15, points: [[11.5, 42], [17.3, 42]]}
  - {type: wall, thickness: 0.15, points: [[18.5, 42], [24.3, 42]]}
  - {type: wall, thickness: 0.15, points: [[25.5, 42], [31.3, 42]]}
  - {type: wall, thickness: 0.15, points: [[32.5, 42], [38.4, 42]]}
  - {type: wall, thickness: 0.15, points: [[39.6, 42], [42.6, 42]]}
  # Walls between the offices.
  - {type: wall, thickness: 0.15, points: [[14.4, 42], [14.4, 49.8]]}
  - {type: wall, thickness: 0.15, points: [[21.4, 42], [21.4, 49.8]]}
  - {type: wall, thickness: 0.15, points: [[28.4, 42], [28.4, 49.8]]}
  - {type: wall, thickness: 0.15, points: [[35.4, 42], [35.4, 49.8]]}
  # East ring wall, the lab's west wall, with the lab's door.
  - {type: wall, thickness: 0.15, points: [[42.6, 25], [42.6, 32]]}
  - {type: wall, thickness: 0.15, points: [[42.6, 33.5], [42.6, 49.8]]}

  # The central block: meeting room A (west) and B (east), a door each on the south side and
  # one between them.
  - {type: wall, thickness: 0.15, points: [[10, 27.6], [10, 39.4], [40, 39.4], [40, 27.6]]}
  - {type: wall, thickness: 0.15, points: [[10, 27.6], [17, 27.6]]}
  - {type: wall, thickness: 0.15, points: [[18.2, 27.6], [32, 27.6]]}
  - {type: wall, thickness: 0.15, points: [[33.2, 27.6], [40, 27.6]]}
  - {type: wall, thickness: 0.15, points: [[25, 27.6], [25, 33]]}
  - {type: wall, thickness: 0.15, points: [[25, 34.2], [25, 39.4]]}

  # The hall: six pillars on a grid, a reception desk, two sofas and a round table.
  - {type: circle, centre: [8, 8], radius: 0.35}
  - {type: circle, centre: [15, 8], radius: 0.35}
  - {type: circle, centre: [22, 8], radius: 0.35}
  - {type: circle, centre: [8, 16], radius: 0.35}
  - {type: circle, centre: [15, 16], radius: 0.35}
  - {type: circle, centre: [22, 16], radius: 0.35}
  - {type: polygon, points: [[1.5, 19], [5.5, 19], [5.5, 20], [2.5, 20], [2.5, 23], [1.5, 23]]}
  - {type: box, centre: [12, 2.0], size: [2.0, 0.9], angle: 0.0}
  - {type: box, centre: [26, 2.0], size: [2.0, 0.9], angle: 0.3}
  - {type: circle, centre: [25, 20.5], radius: 0.6}

  # The store: six rack rows 14 m long and 0.8 m deep, aisles 2.2 m wide.
  - {type: box, centre: [40, 2.5], size: [14, 0.8]}
  - {type: box, centre: [40, 5.5], size: [14, 0.8]}
  - {type: box, centre: [40, 8.5], size: [14, 0.8]}
  - {type: box, centre: [40, 14], size: [14, 0.8]}
  - {type: box, centre: [40, 17], size: [14, 0.8]}
  - {type: box, centre: [40, 20], size: [14, 0.8]}
  - {type: box, centre: [31.2, 23.5], size: [1.2, 1.2], angle: 0.2}   # A pallet.

  # Meeting room A: a long table with chairs. Meeting room B: a table and a plant.
  - {type: box, centre: [17.5, 33.5], size: [6, 2]}
  - {type: circle, centre: [16, 32.1], radius: 0.25}
  - {type: circle, centre: [19, 32.1], radius: 0.25}
  - {type: circle, centre: [16, 34.9], radius: 0.25}
  - {type: circle, centre: [19, 34.9], radius: 0.25}
  - {type: box, centre: [33.5, 35.5], size: [4, 1.6]}
  - {type: circle, centre: [38.8, 38.4], radius: 0.4}

  # The offices: a desk and a chair each, and a cabinet in two of them.
  - {type: box, centre: [9.4, 48.4], size: [2.0, 0.8]}
  - {type: circle, centre: [9.4, 47.4], radius: 0.25}
  - {type: box, centre: [16.4, 48.4], size: [2.0, 0.8]}
  - {type: circle, centre: [16.4, 47.4], radius: 0.25}
  - {type: polygon, points: [[20.9, 43], [21.3, 43], [21.3, 46], [20.9, 46]]}
  - {type: box, centre: [23.4, 48.4], size: [2.0, 0.8]}
  - {type: circle, centre: [23.4, 47.4], radius: 0.25}
  - {type: box, centre: [30.4, 48.4], size: [2.0, 0.8], angle: 0.4}
  - {type: circle, centre: [30.4, 47.2], radius: 0.25}
  - {type: box, centre: [37.4, 48.4], size: [2.0, 0.8]}
  - {type: circle, centre: [37.4, 47.4], radius: 0.25}
  - {type: polygon, points: [[41.9, 44], [42.5, 44], [42.5, 47.5], [41.9, 47.5]]}

  # West room 1: a table and a plant. West room 2: a bed-sized box, a shelf and a corner desk.
  - {type: box, centre: [3, 28], size: [2, 1]}
  - {type: circle, centre: [2, 35], radius: 0.4}
  - {type: box, centre: [2, 47.5], size: [2.5, 1.2]}
  - {type: box, centre: [6.6, 45.5], size: [0.6, 1.8]}
  - {type: polygon, points: [[0.2, 38.5], [2.2, 38.5], [2.2, 39.1], [0.8, 39.1], [0.8, 40.5], [0.2, 40.5]]}

  # The lab: an L-shaped bench on the east wall, a bench island, stools and a hexagonal machine.
  - {type: polygon, points: [[47.8, 27], [49.7, 27], [49.7, 35], [48.8, 35], [48.8, 28], [47.8, 28]]}
  - {type: box, centre: [44, 42], size: [1.0, 4.0]}
  - {type: circle, centre: [47.6, 40], radius: 0.3}
  - {type: circle, centre: [47.6, 44], radius: 0.3}
  - {type: polygon, points: [[44.0, 27.8], [45.0, 27.8], [45.5, 28.6], [45.0, 29.4], [44.0, 29.4], [43.5, 28.6]]}
robot:
  start: [15, 12, 3.141592653589793]
trajectory:
  waypoints:
    # The hall.
    - [4.5, 12]
    - [4.5, 4.5]
    - [26.5, 4.5]
    - [27.5, 11]
    # The store: up and down all seven aisles, past the pallet, and out by its door.
    - [31.5, 11]
    - [31.5, 1.2]
    - [48.4, 1.2]
    - [48.4, 4]
    - [31.5, 4]
    - [31.5, 7]
    - [48.4, 7]
    - [48.4, 11.25]
    - [31.5, 11.25]
    - [31.5, 15.5]
    - [48.4, 15.5]
    - [48.4, 18.5]
    - [31.5, 18.5]
    - [33, 22.7]
    - [48.4, 22.7]
    - [36.75, 22.7]
    # Up into the corridor loop, east, and into the lab.
    - [36.75, 26.3]
    - [41.3, 26.3]
    - [41.3, 32.75]
    - [46, 32.75]
    - [46, 26.8]
    - [46, 47.5]
    - [46, 32.75]
    - [41.3, 32.75]
    # The north corridor and the five offices.
    - [41.3, 40.7]
    - [39, 40.7]
    - [39, 45.5]
    - [39, 40.7]
    - [31.9, 40.7]
    - [31.9, 45.5]
    - [31.9, 40.7]
    - [24.9, 40.7]
    - [24.9, 45.5]
    - [24.9, 40.7]
    - [17.9, 40.7]
    - [17.9, 45.5]
    - [17.9, 40.7]
    - [10.9, 40.7]
    - [10.9, 45.5]
    - [10.9, 40.7]
    # The west wing's two rooms.
    - [8.7, 40.3]
    - [4, 40.8]
    - [4, 44]
    - [4, 40.8]
    - [8.7, 40.3]
    - [8.7, 31.7]
    - [4, 31.7]
    - [8.7, 31.7]
    # The south corridor, both meeting rooms, and back into the hall's north side.
    - [8.7, 26.3]
    - [17.6, 26.3]
    - [17.6, 30.5]
    - [12, 30.5]
    - [12, 37.6]
    - [23.5, 37.6]
    - [23.5, 33.6]
    - [29, 33.6]
    - [29, 37.8]
    - [29, 33.6]
    - [32.6, 33.6]
    - [32.6, 26.3]
    - [20.5, 26.3]
    - [20.5, 22]
    - [28, 22.5]
    - [8, 22]
    # Behind the reception desk.
    - [0.9, 24]
    - [0.9, 17.5]
seed: 2024
