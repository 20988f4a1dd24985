#pragma once
// The simulated robot's options (sim_options.h) in a config file's `sim` section, read at
// the edge (docs/style.md rule 8) by both programs that run the simulator: nxtmap-server
// (--robot sim:WORLD, server/app/run/app_config.h) and nxtmap-robot --driver sim --config.
// Keys carry their unit; angles are degrees in the file and radians inside. An absent key
// keeps its default; a bad value or an unknown key throws ConfigError naming the key path
// and line ("config.yaml: sim.sonar.rays: must be > 0, got '0' (line 9)").
//
//   sim:
//     radius_m: 0.08                           # the body, a disc
//     motion_noise:                            # per motion (motion_noise.h)
//       rotation_sigma_rad_per_rad: 0.018      # turn error sigma, a fraction of the turn
//       distance_sigma_m_per_m: 0.015          # distance error sigma, a fraction of it
//       heading_drift_sigma_rad_per_m: 0.0175  # heading change per metre driven
//       rotation_bias_rad_per_rad: 0           # systematic, in (-1, 1)
//       distance_bias_m_per_m: 0               # systematic, in (-1, 1)
//     drive:
//       linear_speed_m_per_s: 0.1
//       angular_speed_deg_per_s: 60
//       max_step_m: 0.005                      # integration chords
//       max_step_deg: 1
//     sonar:                                   # sim_sonar_options.h
//       model: nxt                             # nxt (the NXT as measured) or seed (seed 3.2)
//       max_range_m: 2.54                      # beyond it, no echo (seed: 0.5)
//       half_angle_deg: 15                     # the cone, in (0, 90) (seed: 20)
//       rays: 31                               # across the cone (seed: 41)
//       noise_sigma_m: 0.012                   # Gaussian range noise ... (seed: 0.02)
//       max_error_m: 0.03                      # ... clipped to +/- this (seed: 0.05)
//       resolution_m: 0.01                     # 0: none
//       smooth_max_incidence_deg: 25           # smooth surfaces answer up to this, [0, 90]
//       soft_echo_probability: 0.5             # soft surfaces, [0, 1] (seed: 0.3)
//       spurious_probability: 0.02             # a false echo, [0, 1] (seed: 0.01)
//       ping_duration_s: 0.03                  # robot time one ping takes
//       # model nxt only (refused with model: seed):
//       reliable_range_m: 1.6                  # a wall answers every ping up to here
//       bias_scale: 0.976                      # reading = scale x true + offset
//       bias_offset_m: 0.019
//       min_range_m: 0.07                      # nearer: no echo or an odd reading
//       oblique_full_deg: 30                   # full echo up to this incidence ...
//       oblique_zero_deg: 80                   # ... none from this one
//       large_target_m: 0.3                    # smaller targets: narrower cone, less range
//       max_echoes: 8                          # [1, 8]; 1: continuous mode
//       min_echo_separation_m: 0.05            # nearer echoes merge
// With model: seed every key defaults to the seed's value (SeedSonarOptions), and the
// outputs are the simulator's from before the NXT model, draw for draw.

#include <string>

#include "common/config.h"
#include "robot-client/sim/sim_options.h"

namespace nxtmap::sim {

inline constexpr const char* kSimSection = "sim";

// Reads the `sim` section `sim` (e.g. root.Section(kSimSection); absent: every default).
SimOptions ReadSimOptions(const ConfigReader& sim);

// The options as the `sim` section's YAML text ("sim:\n  radius_m: 0.08\n..."), every key
// present, numbers written so that reading the text gives back exactly the same options.
std::string SimOptionsToYaml(const SimOptions& options);

}  // namespace nxtmap::sim
