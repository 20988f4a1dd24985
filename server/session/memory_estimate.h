#pragma once
// What a session's map set costs in memory, estimated from its options before anything is
// allocated, so that a set too large for the machine is refused with its cost (checked
// against app.memory_limit_mb, server/app/run/app_config.h) instead of failing half way
// (bad_alloc) or swapping.
//
// Per map (occupancy_grid.h): the Particle and its grid's tile table, twice (the set and
// the copy resampling builds); and every 32 x 32 tile a sonar reading can write, with its
// shared_ptr control block. Copy-on-write shares a tile only until a map writes it, and
// every map writes every tile its sweeps reach, so at worst (no resampling for a while)
// each map owns all of them: the measured peak of the default session with 100,000 maps is
// 3.2 GB, the estimate 3.5 GiB. The reachable tiles are those of the exploration region
// grown by the sonar's reach (range + error margin), and by one tile for the maps' pose
// errors, clipped to the grid.

#include <cstdint>
#include <string>

#include "server/session/session_options.h"

namespace nxtmap {

struct MemoryEstimate {
  std::uint64_t total_bytes = 0;  // the whole map set, at its worst
  std::uint64_t per_map_bytes = 0;
  int maps = 0;
  int width_cells = 0;
  int height_cells = 0;
  std::uint64_t table_tiles = 0;      // the tile table's slots (the whole grid)
  std::uint64_t reachable_tiles = 0;  // tiles the sonar can write
};

// `options` as loaded (options_yaml.h: the grid within option_bounds.h).
MemoryEstimate EstimateSessionMemory(const SessionOptions& options);

// Binary units, three significant digits: "11.9 GiB", "350 MiB", "4.0 GiB", "512 B".
std::string BytesText(std::uint64_t bytes);

}  // namespace nxtmap
