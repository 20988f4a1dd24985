# A small arena for the end-to-end tests: 1.2 m x 1.2 m, walled, the robot at the centre
# of a 3 x 3 grid of search nodes 0.3 m apart (with small_config.yaml). A box stands on the
# upper-right node (0.9, 0.9), so that node is unreachable and the two moves towards it
# are blocked; the other eight nodes are reachable.
name: small
size: [1.2, 1.2]
walls: true
start: [0.6, 0.6, 0.0]
obstacles:
  - {box: [0.82, 0.82, 0.16, 0.16]}
