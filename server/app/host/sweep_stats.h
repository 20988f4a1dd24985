#pragma once
// One sweep's figures for a front end's charts (docs/gui.md 4.6 item 8, "Progress"): the
// map set's effective sample size and the spread of its weights as the sweep left them and,
// in simulation, how far the filter's estimate and odometry alone were from the truth.

#include <optional>
#include <vector>

#include "common/pose2.h"

namespace nxtmap::host {

struct SweepStat {
  int sweep = 0;         // 0 = the start node's sweep
  bool weighted = false;  // false: the first sweep, which weights nothing
  double effective_sample_size = 0.0;
  // The largest and smallest weight times the number of maps: 1 and 1 for a set whose maps
  // all weigh the same, far apart for one that trusts few maps.
  double largest_weight_x_n = 1.0;
  double smallest_weight_x_n = 1.0;
  // Simulated runs: the distance (m) from the true pose to the best map's pose and to the
  // odometry-only pose after the sweep; none when the truth is not known.
  std::optional<double> filter_error_m;
  std::optional<double> odometry_error_m;
};

// The stat of sweep `sweep` from its weights (any positive scale; empty or all zero: an
// even set), N_eff, the poses after it and the truth when known.
SweepStat MakeSweepStat(int sweep, bool weighted, const std::vector<double>& weights, double effective_sample_size,
                        const Pose2& best, const Pose2& odometry, const std::optional<Pose2>& truth);

}  // namespace nxtmap::host
