# The seed's search nodes in the order of least travel and turning, sweeping only the
# readings that would see unknown space (tools/experiments/README.md, "Exploration").
explore:
  route_order: nearest
  sweeps: informative
