# small_config.yaml on the seed preset and sensor: the sim section's test compares odometry drift
# on the seed's route, where it was measured.
preset: seed
mapping:
  maps: 20
  grid: {cell_m: 0.02, width_m: 1.2, height_m: 1.2}
explore:
  area: {width_m: 1.2, height_m: 1.2}
  border_m: 0.3
  spacing_m: 0.3
sim:
  sonar: {model: seed}
