# small_config.yaml's session on the seed preset and the seed's simulated 0.5 m sensor
# (the seed preset test: its outputs are those recorded before the beam model existed).
mapping:
  maps: 20
  grid: {cell_m: 0.02, width_m: 1.2, height_m: 1.2}
explore:
  area: {width_m: 1.2, height_m: 1.2}
  border_m: 0.3
  spacing_m: 0.3
preset: seed
sim:
  sonar: {model: seed}
