# flat/config.yaml with every search node a target in the order of least travel and
# turning, informative sweeps (tools/experiments/README.md, "Exploration").
mapping:
  grid: {cell_m: 0.02, width_m: 5.2, height_m: 4.2}
explore:
  area: {width_m: 5.0, height_m: 4.0}
  border_m: 0.3
  spacing_m: 0.4
  strategy: seed_bfs
  route_order: nearest
  sweeps: informative
