#pragma once
// Whether a map shows an obstacle near a node or along a link (docs/algorithms.md "Reaching
// every node"): a node too close to one is neither a target nor a waypoint, and a link with
// one across it is not tried again.

#include "common/vec2.h"
#include "server/mapping/occupancy_grid.h"

namespace nxtmap {

// True when a cell whose centre lies within radius_m of the segment a-b (of the point, when
// a == b) has log-odds above kOccupiedLogOdds (informative_sweep.h).
bool OccupiedNear(const OccupancyGrid& map, Vec2 a, Vec2 b, double radius_m);

}  // namespace nxtmap
