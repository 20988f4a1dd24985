# flat/config.yaml with the seed's exploration (tools/experiments/README.md, "Exploration").
mapping:
  grid: {cell_m: 0.02, width_m: 5.2, height_m: 4.2}
explore:
  area: {width_m: 5.0, height_m: 4.0}
  border_m: 0.3
  spacing_m: 0.4
  strategy: seed_bfs
  route_order: bfs
  sweeps: full
  link_tries: 1
  arrive_within_m: 0
