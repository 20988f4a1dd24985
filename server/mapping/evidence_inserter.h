#pragma once
// Places one sweep's evidence (sweep_evidence.h) into a map whose pose at the sweep frame's
// origin is `map_pose` (docs/sensor_model.md "The beam model", "The arc model"):
//   1. the free raster, rotated and shifted: each map cell takes the raster cell under its
//      centre;
//   2. then each arc: the echo came from the nearest surface somewhere on the arc, so its
//      occupied evidence goes to the arc's cells in proportion to how likely the map holds
//      each of them occupied, after step 1: cells that this sweep's other readings or
//      earlier sweeps have seen free get little, unknown and occupied cells the most. The
//      likeliest cell gets occupied_log_odds times the arc's profile and reliability.
// Deterministic and free of shared state, so maps can be filled in parallel.

#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/sweep_evidence.h"

namespace nxtmap {

void InsertSweepEvidence(OccupancyGrid& grid, const Pose2& map_pose, const SweepEvidence& evidence);

// Step 1 alone (tests and the first part of InsertSweepEvidence).
void InsertFreeRaster(OccupancyGrid& grid, const Pose2& map_pose, const SweepEvidence& evidence);
// Step 2 for one arc.
void InsertArc(OccupancyGrid& grid, const Pose2& map_pose, const EvidenceArc& arc,
               const BeamModelOptions& options);

}  // namespace nxtmap
