# Like the seed's second evaluation area (Figure 5.2): two boxes and a can in the walled
# 1.6 m x 1.6 m area; one box stands in the explored area's upper right.
name: two-boxes
size: [1.6, 1.6]
walls: true
start: [0.8, 0.8, 0.0]
obstacles:
  - {box: [0.35, 0.40, 0.20, 0.10]}   # lower left
  - {box: [1.00, 1.00, 0.15, 0.15]}   # inside the explored area
  - {circle: [0.60, 1.15, 0.033]}     # a can
