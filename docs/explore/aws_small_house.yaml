# The aws_small_house map of ../shared/datasets, which no world in worlds/ uses, for trying `agm explore` on a
# world it was not tuned on. The start is the free pixel farthest from the rest. Needs ../shared
# beside the repository.
name: aws_small_house
image: ../../../shared/datasets/aws_small_house/map.yaml
robot:
  start: [4.68, -1.97, 0.0]
seed: 1
