# The default (frontier) strategy with no area given: a 3.2 m x 3.2 m grid, twice the arenas' size,
# nodes 0.3 m apart over all of it but 0.3 m at its edges (tools/experiments/README.md).
mapping:
  grid: {cell_m: 0.02, width_m: 3.2, height_m: 3.2}
explore:
  area: auto
  border_m: 0.3
  strategy: frontier
  route_order: nearest
  sweeps: informative
