#pragma once
// Sweeping only where it pays (docs/algorithms.md "Informative sweeps"): the expected
// information gain of each reading of a sweep, read from the current map, and the sweep
// that keeps only the readings worth their robot time. Pure functions of the map.
//
// A reading's gain is the unknown area its cone would see: rays across the cone from the
// sensor out to the reliable range R, each stopping at the first cell the map shows
// occupied (sound does not pass it) or at the grid's edge, summing the area of the samples
// whose cell is still unknown (|L| below kKnownLogOdds).

#include <vector>

#include "common/pose2.h"
#include "common/sweep_spec.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"

namespace nxtmap {

// A cell is known once |L| reaches this: about P(occ) 0.4 or 0.6, what one reading from
// within half the reliable range gives (eq. 3.3, docs/algorithms.md "Perception model").
inline constexpr double kKnownLogOdds = 1.0;
// A cell the map shows occupied stops a ray: P(occ) > 0.65, map.pgm's occupied threshold
// (server/app/README.md "Outputs").
inline constexpr double kOccupiedLogOdds = 0.619;

// The unknown area (m^2) each of `count` readings would see, reading i facing
// pose.theta + i * step_rad from pose's position, as a sweep of `spec` would take them.
std::vector<double> ReadingGains(const OccupancyGrid& grid, const Pose2& pose,
                                 const SweepSpec& spec, const SonarOptions& sonar);

// The unknown area a full sweep of `spec` at `position` would see, summed over its readings
// (the first facing the map's x axis): how much the map does not know around a node.
double UnknownAround(const OccupancyGrid& grid, Vec2 position, const SweepSpec& spec,
                     const SonarOptions& sonar);

// The sweep to take at `pose` instead of `full`: the readings of `full` in the direction
// (counter-clockwise as given, or clockwise with the step negated) that reaches every
// reading of gain >= min_gain_m2 with fewer readings, cut after the last such reading;
// ties go counter-clockwise, the seed's way. Count 0 when no reading reaches min_gain_m2:
// the map already knows the surroundings and the sweep is skipped.
SweepSpec InformativeSweep(const OccupancyGrid& grid, const Pose2& pose, const SweepSpec& full,
                           const SonarOptions& sonar, double min_gain_m2);

}  // namespace nxtmap
