#pragma once
// Applies one sonar reading to an occupancy grid (seed Algorithm 4, APPLY_READING). The
// result equals the seed's whole-grid loop, but only the cells of the bounding box of the
// cone sector are visited, and only tiles the cone reaches are written.

#include <optional>

#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"

namespace nxtmap {

// Adds ConeLogOddsUpdate of every grid cell whose centre lies in the cone of a reading
// `range_m` (nullopt = no echo) taken from `sensor_pose` (position and acoustic axis).
// Cells outside the cone, and tiles that hold none of its cells, are left untouched.
void InsertReading(OccupancyGrid& grid, const Pose2& sensor_pose,
                   const std::optional<double>& range_m, const SonarOptions& options);

}  // namespace nxtmap
