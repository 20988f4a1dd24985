# A small flat for the "whole flat" experiment (tools/experiments/README.md): 5 m x 4 m,
# three rooms off a middle hall through 0.6 m doorways, a table, a plant, a cupboard and a
# box. Use it with config.yaml beside it (a 5.2 m x 4.2 m grid, nodes 0.4 m apart over the
# whole flat):
#   nxtmap-server --headless --robot sim:tools/experiments/flat/flat.yaml \
#     --config tools/experiments/flat/config.yaml
name: flat
size: [5.0, 4.0]
walls: true
start: [2.5, 2.0, 0.0]
obstacles:
  # the left room's wall, a door at y 1.6-2.4
  - {box: [1.575, 0.0, 0.05, 1.6]}
  - {box: [1.575, 2.4, 0.05, 1.6]}
  # the right rooms' wall, a door at y 0.4-1.0
  - {box: [3.375, 0.0, 0.05, 0.4]}
  - {box: [3.375, 1.0, 0.05, 3.0]}
  # between the two right rooms, a door at x 4.0-4.6
  - {box: [3.425, 2.375, 0.575, 0.05]}
  - {box: [4.6, 2.375, 0.4, 0.05]}
  - {box: [0.3, 0.3, 0.6, 0.4]}   # table
  - {circle: [2.5, 3.2, 0.1]}     # plant
  - {box: [4.3, 3.2, 0.5, 0.6]}   # cupboard
  - {box: [4.2, 0.4, 0.4, 0.4]}   # box
