# The frontier strategy over the seed's hand-set area (tools/experiments/README.md).
explore:
  strategy: frontier
  route_order: nearest
  sweeps: informative
