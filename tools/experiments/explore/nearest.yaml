# The seed's search nodes, every one a target, in the order of least travel and turning,
# sweeping only the readings that would see unknown space (tools/experiments/README.md,
# "Exploration").
explore:
  strategy: seed_bfs
  route_order: nearest
  sweeps: informative
