# nxtmap session configuration: every key with its default (the seed's evaluation, seed 5).
# Units are in the key names; angles are in degrees here and radians inside the program.
# An absent key keeps its default; an unknown key or a bad value is refused with a message
# naming the key. Loaded by server/session/options_yaml.h; docs/algorithms.md names the models.
# Sizes are bounded (server/session/option_bounds.h) so that no value makes a session
# allocate without limit or compute for hours before its first move; a value outside is
# refused with the key, the value and the range. The memory the map set needs (maps x the
# grid's tiles within the sonar's reach) is checked against nxtmap-server's
# app.memory_limit_mb (4096 by default: server/app/README.md).

mapping:
  maps: 100                # map set size (seed 3.1: 50 to 100 maps); > 0, within app.memory_limit_mb
  threads: 1               # parallel loop over maps; results are identical for any count; 1 to 256
  grid:                    # the mapped area, centred on explore.area.centre_m
    cell_m: 0.02           # cell side (seed 5: 2 cm); 0.005 to 1: the sonar resolves 1 cm at +/- 5 cm
    width_m: 1.6           # seed 5: 1.6 m x 1.6 m; at most 10000 cells a side (200 m at 2 cm)
    height_m: 1.6          # and 25000000 cells in all (100 m x 100 m at 2 cm)
  motion_noise:            # seed Algorithm 2: standard deviation per unit of motion
    a_rad_per_rad: 0.0185  # A: rotation error per radian turned (~5 deg on 90 deg, 3 sigma)
    b_rad_per_m: 0.005     # B: heading error per metre driven
    c_m_per_m: 0.015       # C: distance error per metre driven
    d_m_per_rad: 0.002     # D: distance error per radian turned
  sonar:                   # seed 3.2, the NXT ultrasonic sensor
    range_m: 0.5           # R: reliable range; echoes at or beyond it count as no echo
    half_angle_deg: 20     # beta: half the cone angle
    error_m: 0.05          # e: error margin (+/-): the surface band around the range
    p_max: 0.98            # clamp of eq. 3.3 (< 1 keeps the log-odds finite)
  weighting:               # seed Algorithm 3
    sigma_m: 0.05          # sigma of g(d) = exp(-d^2 / (2 sigma^2))
  resampling:
    method: seed_threshold # seed_threshold (seed Algorithm 5) or systematic (low variance)
    threshold: 0.7         # seed_threshold: maps weighing more than this survive
    min_effective_fraction: 0.5  # systematic: resample when N_eff < this * maps

explore:                   # seed 3.3: search nodes and breadth-first routes
  area:                    # the mapped area the nodes are placed in; or area: auto (frontier
                           # only): the whole mapping grid, nodes targeted as the sensor finds them
    centre_m: [0, 0]       # the centre node, where the robot starts (heading 0)
    width_m: 1.6
    height_m: 1.6
  border_m: 0.5            # nodes keep this far from the area's edge (0.6 m x 0.6 m explored)
  spacing_m: 0.3           # distance between neighbouring nodes (a 3 x 3 grid); 0.05 to 100,
                           # and at most 10000 nodes (a sweep each: days of robot time)
  strategy: frontier       # seed_bfs: every node in turn (seed 3.3); frontier: nodes the map
                           # shows free whose sweep would still see unknown space
  route_order: nearest     # bfs: fewest hops (seed Algorithm 6); nearest: least travel and turning
  sweeps: informative      # full: every reading at every node reached (seed 4.3); informative:
                           # only the readings that would see unknown space, none when none would
  min_reading_gain_m2: 0.005 # informative: unknown area a reading must see (a cone is 0.087 m^2)
  turn_cost_m_per_rad: 0.1 # nearest: driving a radian of turning costs (60 deg/s against 0.1 m/s)
  clearance_m: 0.04        # not seed_bfs with bfs: a node with an occupied cell this near is
                           # inside an obstacle on the map (no target, no waypoint)
  link_tries: 1            # blocks before a link is removed for good (1: the seed's); with more,
                           # it is set aside and tried again when nothing else is left; 1 to 10

session:                   # seed Figure 4.2
  seed: 1                  # seed of the random generator: same seed, same maps; 0 to 2^64 - 1
  sweep:                   # seed 4.3: 23 readings 15 degrees apart at every node
    count: 23              # 1 to 255, what a SWEEP_REQUEST carries
    step_deg: 15           # (0, 360]
  max_back_off_attempts: 3 # moves back to the previous node after a blocked move; 1 to 100
  synchronise_to: best     # pose the robot is set to after a sweep: best (seed) or weighted_mean
  start_heading_deg: 0     # the robot's heading at the start node in the map frame (sim: the world's)
