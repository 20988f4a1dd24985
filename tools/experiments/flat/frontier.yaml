# Session config for flat.yaml: the grid covers the whole flat, search nodes 0.4 m apart
# over it (0.3 m from the outer walls): 99 nodes, some inside walls and furniture.
mapping:
  grid: {cell_m: 0.02, width_m: 5.2, height_m: 4.2}
explore:
  area: {width_m: 5.0, height_m: 4.0}
  border_m: 0.3
  spacing_m: 0.4
  # frontier: tools/experiments/README.md, "Exploration"
  strategy: frontier
  route_order: nearest
  sweeps: informative
