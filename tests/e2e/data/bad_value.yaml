mapping:
  maps: many
