# The TurtleBot3 house (Gazebo), from the GMapping map in maps/turtlebot3_house.{pgm,yaml}
# (source in README.md). Its occupied pixels are the static geometry; unknown pixels count as
# free, so the tour stays inside the house. The map covers [-10, 9.2] x [-10, 9.2].
name: turtlebot3_house
image: maps/turtlebot3_house.yaml
robot:
  start: [-4.2, 1.0, 1.5707963267948966]
trajectory:
  waypoints:
    # The living room, and down through the narrow door into the south-west room.
    - [-4.2, 2.75]
    - [-6.25, 2.75]
    - [-6.25, -3.4]
    - [-6.25, 2.75]
    - [-6.25, 4.2]
    - [-0.8, 4.2]
    - [-0.8, 1.0]
    # East along the passage below the small room, round the north-east room.
    - [-0.8, 0.45]
    - [2.9, 0.45]
    - [2.9, 4.0]
    - [6.6, 4.0]
    - [6.6, 1.0]
    # The south-east room.
    - [6.05, 0.6]
    - [6.05, -1.3]
    - [5.3, -2.0]
    - [5.3, -4.9]
    - [6.6, -4.9]
    - [6.6, -1.3]
    - [6.05, -0.9]
    - [6.05, 0.6]
    # Into the small room from its open north side.
    - [2.9, 4.65]
    - [1.0, 4.6]
    - [1.0, 1.6]
    - [1.0, 4.6]
seed: 3
