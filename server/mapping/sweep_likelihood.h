#pragma once
// The likelihood of a sweep given a map and a pose (docs/sensor_model.md "The sweep's
// likelihood"): the product over the sweep's readings of each reading's likelihood, in log
// space. A reading with an echo is likely when some point of its arc is occupied (the echo
// came from the likeliest of them) and the space before it is free; a no-echo reading is
// likely when the space in front of it is free. With p the occupancy probability of the cell
// under a point,
//   log L(reading) = w_arc * log(floor_arc + (1 - floor_arc) * max over arc points p)
//                  + w_free * sum over free points log(1 - (1 - floor_free) * p)
// (w_arc = the range's reliability, w_free = 1 / free points, times no_echo_free_fraction
// for no echo). The floors are the chance that a reading is wrong (a false echo, a missed
// surface): no single reading can veto a map. Unknown cells (p = 0.5) give the same value
// in every map, so only what a map knows tells maps apart.

#include <array>

#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/sweep_evidence.h"

namespace nxtmap {

struct LikelihoodOptions {
  double arc_floor = 0.05;   // a false echo: an arc on free cells is unlikely, not impossible
  double free_floor = 0.1;   // a missed surface: an occupied cell before the echo
  // The exponent the sweep's log-likelihood is multiplied by before it weighs the maps
  // (tempering): readings of one sweep are not independent (neighbouring cones overlap,
  // one misplaced map misplaces them all), so their product overstates the evidence.
  double temper = 1.0;

  friend bool operator==(const LikelihoodOptions&, const LikelihoodOptions&) = default;
};

class SweepScorer {
 public:
  SweepScorer(const SweepEvidence& evidence, const LikelihoodOptions& options);

  // log L(sweep | map, map_pose), untempered; map_pose is the map's pose at the sweep
  // frame's origin. 0 for a sweep with no points.
  double LogLikelihood(const OccupancyGrid& grid, const Pose2& map_pose) const;

  const LikelihoodOptions& options() const { return options_; }

 private:
  // Cells are read through tables over the log-odds in steps of 1/16 (the bound is 20), so
  // no exp() or log() is taken per point.
  static constexpr int kStepsPerUnit = 16;
  static constexpr int kTableSize = 2 * 20 * kStepsPerUnit + 1;
  int TableIndex(float log_odds) const;

  const SweepEvidence& evidence_;
  LikelihoodOptions options_;
  std::array<double, kTableSize> log_free_{};
  std::array<double, kTableSize> log_arc_{};
  int unknown_index_ = 0;
};

}  // namespace nxtmap
