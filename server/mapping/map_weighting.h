#pragma once
// Map weighting (docs/algorithms.md "Map weighting"; seed Algorithm 3, WEIGHT_READING): how well
// a reading agrees with a map, max over grid cells c of g(|c - endpoint|) * P_occ(c),
// g(d) = exp(-d^2 / (2 sigma^2)), so a reading ending on a certain obstacle weighs 1.

#include <optional>
#include <span>

#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"

namespace nxtmap {

struct WeightingOptions {
  // sigma of g(d); the seed leaves it open, docs/algorithms.md suggests the sonar's error margin.
  double sigma_m = 0.05;
};

// g(d) = exp(-d^2 / (2 sigma^2)), unnormalised: g(0) = 1.
double DistanceLikelihood(double distance_m, const WeightingOptions& options);

// The weight in [0, 1] of a reading with an echo at `range_m` from `sensor_pose` (endpoint
// = sensor position + range_m along the axis). Exactly the seed's maximum over the grid's
// cells (cells outside the grid do not take part, as in the seed's loop), found by
// searching square rings of cells outward from the endpoint and stopping once g of the
// ring's nearest possible distance cannot beat the best found (P_occ <= 1).
double WeightReading(const OccupancyGrid& grid, const Pose2& sensor_pose, double range_m,
                     const WeightingOptions& options);

}  // namespace nxtmap
