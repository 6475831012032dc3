# The robotis_office_real map of ../shared/datasets, which no world in worlds/ uses, for trying `agm explore` on a
# world it was not tuned on. The start is the free pixel farthest from the rest. Needs ../shared
# beside the repository.
name: robotis_office_real
image: ../../../shared/datasets/robotis_office_real/map_office_raw.yaml
robot:
  start: [-0.22, 2.43, 0.0]
seed: 1
