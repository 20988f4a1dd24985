#pragma once
// Loading the session's options from YAML at the edge (docs/style.md rule 8), and writing the
// effective options back as YAML text for session logs. Keys are snake_case with the unit
// in the name (`cell_m`, `half_angle_deg`); angles are degrees in files and radians inside.
// A bad value or an unknown key throws ConfigError naming the key path ("config:
// mapping.sonar.half_angle_deg: must be in (0, 90), got '95' (line 12)"); an absent key
// keeps its default. server/session/default_config.yaml lists every key with its default.
//
// Layout:
//   mapping:  maps, threads, grid {cell_m, width_m, height_m},
//             motion_noise {a_rad_per_rad, b_rad_per_m, c_m_per_m, d_m_per_rad},
//             sonar {range_m, half_angle_deg, error_m, p_max}, weighting {sigma_m},
//             resampling {method: seed_threshold | systematic, threshold,
//                         min_effective_fraction}
//   explore:  area {centre_m: [x, y], width_m, height_m}, border_m, spacing_m
//   session:  seed, sweep {count, step_deg}, max_back_off_attempts
// The log-odds bound is the constant kLogOddsBound (occupancy_grid.h), not a key.

#include <string>

#include "common/config.h"
#include "server/session/session_options.h"

namespace nxtmap {

// The root sections ReadSessionOptions reads; a program with more sections of its own
// rejects unknown root keys itself, with these added to its list.
inline constexpr const char* kPresetKey = "preset";
inline constexpr const char* kMappingSection = "mapping";
inline constexpr const char* kExploreSection = "explore";
inline constexpr const char* kSessionSection = "session";

// Each reads one section (absent keys keep the defaults) and rejects unknown keys in it.
ParticleSetOptions ReadMappingOptions(const ConfigReader& mapping, const ParticleSetOptions& base = {});
ExploreOptions ReadExploreOptions(const ConfigReader& explore, const ExploreOptions& base = {});

// Reads the root key `preset` (seed or default; absent: default, presets.h) and the mapping,
// explore and session sections of `root` on top of it (other root keys are left to the
// caller), then checks them together: the exploration region must lie inside the
// mapping grid, which is centred on the area's centre.
SessionOptions ReadSessionOptions(const ConfigReader& root);

// ReadSessionOptions over a whole document whose only root keys are the three sections.
SessionOptions LoadSessionOptions(const YAML::Node& root, const std::string& source_name);

// The options as YAML text in the layout above, every key present, numbers written so
// that loading the text gives back exactly the same options.
std::string SessionOptionsToYaml(const SessionOptions& options);

}  // namespace nxtmap
