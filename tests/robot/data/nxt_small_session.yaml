# A short session for the NXT driver over a Bluetooth-slow link (nxt_session_test.cpp):
# three search nodes in a row 0.3 m apart, sweeps of 6 readings 60 degrees apart.
mapping:
  maps: 10
explore:
  area:
    centre_m: [0, 0]
    width_m: 1.6
    height_m: 1.0
  border_m: 0.5
  spacing_m: 0.3
session:
  sweep:
    count: 6
    step_deg: 60
