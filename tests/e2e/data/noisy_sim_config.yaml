# small_config.yaml's session with a much noisier simulated robot (the sim section,
# server/app/README.md): about 4 times the default turn and distance errors, 6 times the
# heading drift.
preset: seed  # as small_seed_config.yaml: the drift is compared on the seed's route
mapping:
  maps: 20
  grid: {cell_m: 0.02, width_m: 1.2, height_m: 1.2}
explore:
  area: {width_m: 1.2, height_m: 1.2}
  border_m: 0.3
  spacing_m: 0.3
sim:
  sonar: {model: seed}
  motion_noise:
    rotation_sigma_rad_per_rad: 0.08
    distance_sigma_m_per_m: 0.06
    heading_drift_sigma_rad_per_m: 0.1
