# frontier_auto.yaml's grid and strategy with the room's area set by hand: the arenas'
# 1.6 m x 1.6 m, nodes 0.2 m from its walls, the same 5 x 5 nodes inside the room as
# frontier_auto.yaml places there (tools/experiments/README.md, "Exploration").
mapping:
  grid: {cell_m: 0.02, width_m: 3.2, height_m: 3.2}
explore:
  area: {width_m: 1.6, height_m: 1.6}
  border_m: 0.2
  strategy: frontier
  route_order: nearest
  sweeps: informative
