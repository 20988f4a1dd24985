#pragma once
// The scan-matched proposal (docs/sensor_model.md "The scan-matched proposal"; GMapping's
// scanMatch): each map's pose after the motion model is moved to the nearby pose that makes
// the sweep likeliest against that map, by hill climbing: try a step in +/- x, +/- y and
// +/- heading, take the best that improves, halve the steps when none does. The search stays
// within max_shift_m and max_turn_rad of the start, so a map never jumps to a distant look-
// alike. The motion model's sample is where the search starts, so the maps keep their spread
// where the sweep says nothing (unknown map, no echo).

#include "common/angle.h"
#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/sweep_likelihood.h"

namespace nxtmap {

struct ScanMatchOptions {
  bool enabled = true;
  double step_m = 0.02;                   // the first steps
  double step_rad = DegToRad(1.5);
  int halvings = 3;                       // then 1 cm and 0.75 degrees, and so on
  int max_evaluations = 24;               // likelihoods per map and sweep, the start included
  double max_shift_m = 0.08;
  double max_turn_rad = DegToRad(6.0);

  friend bool operator==(const ScanMatchOptions&, const ScanMatchOptions&) = default;
};

struct MatchResult {
  Pose2 pose;
  double log_likelihood = 0.0;  // untempered, at `pose`
  int evaluations = 0;
};

MatchResult MatchSweep(const SweepScorer& scorer, const OccupancyGrid& grid, const Pose2& start,
                       const ScanMatchOptions& options);

}  // namespace nxtmap
