# Session config for the end-to-end tests: a 1.2 m mapped area (the small arena), the
# central 0.6 m explored with 0.3 m spacing, 20 maps so a session takes well under a second.
mapping:
  maps: 20
  grid: {cell_m: 0.02, width_m: 1.2, height_m: 1.2}
explore:
  area: {width_m: 1.2, height_m: 1.2}
  border_m: 0.3
  spacing_m: 0.3
