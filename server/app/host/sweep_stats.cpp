#include "server/app/host/sweep_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace nxtmap::host {
namespace {

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

SweepStat MakeSweepStat(int sweep, bool weighted, const std::vector<double>& weights, double effective_sample_size,
                        const Pose2& best, const Pose2& odometry, const std::optional<Pose2>& truth) {
  SweepStat s;
  s.sweep = sweep;
  s.weighted = weighted;
  s.effective_sample_size = effective_sample_size;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (!weights.empty() && total > 0.0) {
    const auto [lo, hi] = std::minmax_element(weights.begin(), weights.end());
    const double n = static_cast<double>(weights.size());
    s.largest_weight_x_n = *hi / total * n;
    s.smallest_weight_x_n = *lo / total * n;
  }
  if (truth) {
    s.filter_error_m = Distance(best, *truth);
    s.odometry_error_m = Distance(odometry, *truth);
  }
  return s;
}

}  // namespace nxtmap::host
