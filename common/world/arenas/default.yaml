# Like the seed's first evaluation area (Figure 5.1): a 1.6 m x 1.6 m walled area with a
# few boxes and a can, the robot starting at the centre of the 0.6 m x 0.6 m explored area
# ([0.5, 1.1] in x and y). Two boxes reach into the explored area's corners, so some moves
# between search nodes are blocked; the can stands inside it.
name: default
size: [1.6, 1.6]
walls: true
start: [0.8, 0.8, 0.0]
obstacles:
  - {box: [0.25, 0.95, 0.20, 0.15]}   # upper left, reaching into the explored area
  - {box: [1.15, 0.30, 0.12, 0.30]}   # a long box on the right
  - {box: [0.55, 0.20, 0.25, 0.12]}   # low box at the bottom
  - {circle: [1.00, 1.05, 0.033]}     # a drinks can, 66 mm across
