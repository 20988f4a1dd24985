#pragma once
// What a map knows of the strip between two points (docs/algorithms.md "Reaching every
// node"): how many of the strip's cells it shows occupied, free and unknown. The exploration
// asks it before trying a blocked link again.

#include "common/vec2.h"
#include "server/mapping/occupancy_grid.h"

namespace nxtmap {

struct CorridorView {
  int occupied = 0;  // log-odds above kOccupiedLogOdds (informative_sweep.h)
  int free = 0;      // log-odds below -kKnownLogOdds
  int unknown = 0;   // the rest, and cells outside the grid
};

// The cells whose centres lie within half_width_m of the segment a-b.
CorridorView ViewCorridor(const OccupancyGrid& map, Vec2 a, Vec2 b, double half_width_m);

}  // namespace nxtmap
