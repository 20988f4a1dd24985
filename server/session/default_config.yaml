# nxtmap session configuration: every key with its default, the `default` preset
# (server/session/presets.h). `preset: seed` starts instead from the seed report's algorithms
# exactly as it describes them (its 0.5 m cone model, map weighting, threshold resampling,
# synchronising to the best map); every key given below then applies on top of the preset.
# Units are in the key names; angles are in degrees here and radians inside the program.
# An absent key keeps its default; an unknown key or a bad value is refused with a message
# naming the key. Loaded by server/session/options_yaml.h; docs/algorithms.md names the models.
# Sizes are bounded (server/session/option_bounds.h) so that no value makes a session
# allocate without limit or compute for hours before its first move; a value outside is
# refused with the key, the value and the range. The memory the map set needs (maps x the
# grid's tiles within the sonar's reach) is checked against nxtmap-server's
# app.memory_limit_mb (4096 by default: server/app/README.md).

preset: default            # default or seed

mapping:
  maps: 100                # map set size (seed 3.1: 50 to 100 maps); > 0, within app.memory_limit_mb
  threads: 1               # parallel loop over maps; results are identical for any count; 1 to 256
  grid:                    # the mapped area, centred on explore.area.centre_m
    cell_m: 0.02           # cell side (seed 5: 2 cm); 0.005 to 1: the sonar resolves 1 cm at +/- 5 cm
    width_m: 1.6           # seed 5: 1.6 m x 1.6 m; at most 10000 cells a side (200 m at 2 cm)
    height_m: 1.6          # and 25000000 cells in all (100 m x 100 m at 2 cm)
  motion_noise:            # seed Algorithm 2: standard deviation per unit of motion
    a_rad_per_rad: 0.0185  # A: rotation error per radian turned (~5 deg on 90 deg, 3 sigma)
    b_rad_per_m: 0.0175    # B: heading error per metre driven (seed: 0.005; the simulated NXT's
                           # measured drift is about 1 degree a metre)
    c_m_per_m: 0.015       # C: distance error per metre driven
    d_m_per_rad: 0.002     # D: distance error per radian turned
  model: beam              # beam (docs/sensor_model.md "The beam model") or seed_cone (seed Algorithm 4)
  sweep_turn_noise: 1      # the sweep's turns err as any turn: heading noise of this x A per radian
                           # turned, before the next motion (seed: 0, the turning taken as exact)
  beam:                    # model beam: the NXT ultrasonic sensor to its 2.54 m
    max_range_m: 2.54      # the sensor's 255 cm is "nothing"; at or beyond it: no echo
    reliable_range_m: 1.6  # walls answer reliably to here; evidence fades beyond. The robot's
                           # HELLO sets it (and half_angle_deg) unless this file does
    half_angle_deg: 15     # half the cone
    min_range_m: 0.07      # nearer readings say nothing (the sensor's ring-down)
    range_scale: 0.976     # calibration: reading = range_scale x true + range_offset_m
    range_offset_m: 0.019
    sigma_m: 0.017         # range sigma at r: sigma_m + sigma_per_m x r
    sigma_per_m: 0.01
    band_sigmas: 0.8       # the surface band: within this many sigma of the echo
    arc_sharpness: 1       # an arc cell's share of the echo: (q / q_best)^arc_sharpness
    arc_spread_cells: 8    # with n equally likely arc cells, each gets min(1, this / n) of it
    arc_edge_weight: 1     # the echo's prior at the cone's edge (1 on the axis)
    free_log_odds: -0.85   # one reading's free-space evidence near the axis
    occupied_log_odds: 3     # one echo's surface evidence, on the likeliest arc cell
    no_echo_free_fraction: 0.4  # a no-echo reading's free evidence, as a fraction
    later_echo_fraction: 0      # a later echo's surface evidence, as a fraction (the likelihood
                                # counts later echoes anyway)
  likelihood:              # model beam: the sweep's likelihood (docs/sensor_model.md)
    arc_floor: 0.05        # a false echo's chance: an arc on free cells is unlikely, not impossible
    free_floor: 0.1        # a missed surface's chance
    temper: 1              # the weights use likelihood^temper
  scan_match:              # model beam: each map's pose moved to its sweep's likeliest nearby pose
    enabled: true
    step_m: 0.02           # first steps; halved when no step improves
    step_deg: 1.5
    halvings: 3
    max_evaluations: 24    # likelihoods per map and sweep
    max_shift_m: 0.08      # the search stays this close to the motion model's sample
    max_turn_deg: 6
  sonar:                   # model seed_cone: seed 3.2, the NXT ultrasonic sensor
    range_m: 0.5           # R: reliable range; echoes at or beyond it count as no echo
    half_angle_deg: 20     # beta: half the cone angle
    error_m: 0.05          # e: error margin (+/-): the surface band around the range
    p_max: 0.98            # clamp of eq. 3.3 (< 1 keeps the log-odds finite)
  weighting:               # model seed_cone: seed Algorithm 3
    sigma_m: 0.05          # sigma of g(d) = exp(-d^2 / (2 sigma^2))
  resampling:
    method: systematic     # systematic (low variance, on N_eff) or seed_threshold (seed Algorithm 5)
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
  clearance_m: 0.06        # not seed_bfs with bfs: a node with an occupied cell this near is
                           # inside an obstacle on the map (no target, no waypoint)
  link_tries: 2            # blocks before a link is removed for good (1: the seed's); with more,
                           # it is set aside and tried again when nothing else is left; 1 to 10
  retry_min_nodes: 3       # link_tries above 1: links set aside are tried again only when they
                           # lead on to this many unexplored nodes (a room, not a corner)
  arrive_within_m: 0.08    # a move stopped short this near its node arrived there (0: the seed's)

session:                   # seed Figure 4.2
  seed: 1                  # seed of the random generator: same seed, same maps; 0 to 2^64 - 1
  sweep:                   # seed 4.3: 23 readings 15 degrees apart at every node
    count: 23              # 1 to 255, what a SWEEP_REQUEST carries
    step_deg: 15           # (0, 360]
  max_back_off_attempts: 3 # moves back to the previous node after a blocked move; 1 to 100
  synchronise_to: weighted_mean  # pose the robot is set to after a sweep: weighted_mean or best (seed)
  start_heading_deg: 0     # the robot's heading at the start node in the map frame (sim: the world's)
