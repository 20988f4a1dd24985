# The seed's exploration (docs/algorithms.md "Search nodes and routes"): every search node in
# breadth-first order, a full sweep wherever the robot arrives (tools/experiments/README.md,
# "Exploration").
explore:
  strategy: seed_bfs
  route_order: bfs
  sweeps: full
  link_tries: 1
  arrive_within_m: 0
