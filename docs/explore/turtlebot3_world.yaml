# The turtlebot3_world map of ../shared/datasets, which no world in worlds/ uses, for trying `agm explore` on a
# world it was not tuned on. The start is the free pixel farthest from the rest. Needs ../shared
# beside the repository.
name: turtlebot3_world
image: ../../../shared/datasets/turtlebot3_world/map.yaml
robot:
  start: [-1.97, 0.08, 0.0]
seed: 1
