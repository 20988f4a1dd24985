sim:
  sonar:
    spurious_probability: 2
