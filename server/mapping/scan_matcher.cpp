#include "server/mapping/scan_matcher.h"

#include <array>
#include <cmath>

namespace nxtmap {

MatchResult MatchSweep(const SweepScorer& scorer, const OccupancyGrid& grid, const Pose2& start,
                       const ScanMatchOptions& options) {
  MatchResult best{start, scorer.LogLikelihood(grid, start), 1};
  if (!options.enabled) return best;
  double step_m = options.step_m, step_rad = options.step_rad;
  int halvings_left = options.halvings;
  while (best.evaluations < options.max_evaluations) {
    const std::array<Pose2, 6> moves{
        MakePose(best.pose.x + step_m, best.pose.y, best.pose.theta),
        MakePose(best.pose.x - step_m, best.pose.y, best.pose.theta),
        MakePose(best.pose.x, best.pose.y + step_m, best.pose.theta),
        MakePose(best.pose.x, best.pose.y - step_m, best.pose.theta),
        MakePose(best.pose.x, best.pose.y, best.pose.theta + step_rad),
        MakePose(best.pose.x, best.pose.y, best.pose.theta - step_rad)};
    Pose2 next = best.pose;
    double next_ll = best.log_likelihood;
    for (const Pose2& candidate : moves) {
      if (best.evaluations >= options.max_evaluations) break;
      if (std::hypot(candidate.x - start.x, candidate.y - start.y) > options.max_shift_m ||
          std::abs(AngleDiff(candidate.theta, start.theta)) > options.max_turn_rad) {
        continue;
      }
      const double ll = scorer.LogLikelihood(grid, candidate);
      ++best.evaluations;
      if (ll > next_ll) {
        next = candidate;
        next_ll = ll;
      }
    }
    if (next_ll > best.log_likelihood) {
      best.pose = next;
      best.log_likelihood = next_ll;
    } else if (halvings_left-- > 0) {
      step_m *= 0.5;
      step_rad *= 0.5;
    } else {
      break;
    }
  }
  return best;
}

}  // namespace nxtmap
