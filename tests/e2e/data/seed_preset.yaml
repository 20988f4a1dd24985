# The seed preset with the seed's simulated 0.5 m sensor: the seed report's system as it was.
preset: seed
sim:
  sonar: {model: seed}
