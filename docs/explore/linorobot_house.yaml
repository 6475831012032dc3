# The linorobot house map of ../shared/datasets (a small house in a 99 m square of unknown
# pixels), for `agm explore`: with image_unknown: occupied the unknown outside bounds the world,
# so the house is what is explored (without it the robot roams the empty square). The start is
# the free pixel farthest from any other pixel class. Needs ../shared beside the repository.
name: linorobot_house
image: ../../../shared/datasets/linorobot_house/house.yaml
image_unknown: occupied
robot:
  start: [0.98, -0.77, 0.0]
seed: 1
