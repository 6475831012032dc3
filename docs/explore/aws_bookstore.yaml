# The aws_bookstore map of ../shared/datasets, which no world in worlds/ uses, for trying `agm explore` on a
# world it was not tuned on. The start is the free pixel farthest from the rest. Needs ../shared
# beside the repository.
name: aws_bookstore
image: ../../../shared/datasets/aws_bookstore/map.yaml
robot:
  start: [-2.62, 5.38, 0.0]
seed: 1
