# The frontier strategy on the flat with no area given: a 6.4 m x 5.4 m grid (the flat is
# 5 m x 4 m), nodes 0.4 m apart over all of it but 0.3 m at its edges
# (tools/experiments/README.md, "Exploration").
mapping:
  grid: {cell_m: 0.02, width_m: 6.4, height_m: 5.4}
explore:
  area: auto
  border_m: 0.3
  spacing_m: 0.4
  strategy: frontier
  route_order: nearest
  sweeps: informative
