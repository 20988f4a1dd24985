#include "server/mapping/map_weighting.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nxtmap {

double DistanceLikelihood(double distance_m, const WeightingOptions& options) {
  return std::exp(-distance_m * distance_m / (2.0 * options.sigma_m * options.sigma_m));
}

// Seed Algorithm 3 (docs/algorithms.md "Map weighting"), searched outward from the endpoint.
// Ring k holds the cells at Chebyshev distance k from the endpoint's cell; since the
// endpoint lies inside that cell, every centre in ring k >= 1 is at least (k - 1/2) cells
// away, so once g((k - 1/2) * resolution) <= best no later cell can win (g * P_occ <= g, and
// the seed keeps the first maximum: `if w > weight`). Within a ring two cheap tests skip a
// cell that cannot win: g(d) <= best, or P_occ <= best (log-odds below logit(best)).
double WeightReading(const OccupancyGrid& grid, const Pose2& sensor_pose, double range_m,
                     const WeightingOptions& options) {
  const GridGeometry& geometry = grid.geometry();
  const Vec2 end{sensor_pose.x + range_m * std::cos(sensor_pose.theta),
                 sensor_pose.y + range_m * std::sin(sensor_pose.theta)};
  const CellIndex ec = geometry.WorldToCell(end);
  const double resolution = geometry.resolution_m();
  const double two_sigma_sq = 2.0 * options.sigma_m * options.sigma_m;

  // Rings that cannot reach the grid are skipped; the search ends after the ring that
  // covers the whole grid.
  const int gx0 = 0, gy0 = 0, gx1 = geometry.width() - 1, gy1 = geometry.height() - 1;
  const auto gap = [](int v, int lo, int hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0); };
  const int k_first = std::max(gap(ec.x, gx0, gx1), gap(ec.y, gy0, gy1));
  const int k_last = std::max(std::max(std::abs(ec.x - gx0), std::abs(ec.x - gx1)),
                              std::max(std::abs(ec.y - gy0), std::abs(ec.y - gy1)));

  double best = 0.0;
  double best_d_sq = std::numeric_limits<double>::infinity();    // g(d) > best iff d^2 < this
  double best_log_odds = -std::numeric_limits<double>::infinity();  // P > best iff L > this

  const auto visit = [&](int x, int y) {
    const CellIndex c{x, y};
    const Vec2 centre = geometry.CellCentre(c);
    const double dx = centre.x - end.x, dy = centre.y - end.y;
    const double d_sq = dx * dx + dy * dy;
    if (d_sq >= best_d_sq) return;
    const double log_odds = grid.LogOdds(c);
    if (log_odds < best_log_odds) return;
    const double w = DistanceLikelihood(std::sqrt(d_sq), options) * LogOddsToProbability(log_odds);
    if (w > best) {
      best = w;
      best_d_sq = -two_sigma_sq * std::log(best) * (1.0 + 1e-12) + 1e-18;
      best_log_odds = best < 1.0 ? ProbabilityToLogOdds(best) - 1e-9 : kLogOddsBound;
    }
  };

  for (int k = k_first; k <= k_last; ++k) {
    if (k >= 1 && DistanceLikelihood((k - 0.5) * resolution, options) <= best) break;
    const int y_lo = ec.y - k, y_hi = ec.y + k, x_lo = ec.x - k, x_hi = ec.x + k;
    const int xa = std::max(x_lo, gx0), xb = std::min(x_hi, gx1);
    if (k == 0) {
      visit(ec.x, ec.y);
      continue;
    }
    // Bottom and top rows, then the columns between them.
    if (y_lo >= gy0) for (int x = xa; x <= xb; ++x) visit(x, y_lo);
    if (y_hi <= gy1) for (int x = xa; x <= xb; ++x) visit(x, y_hi);
    const int ya = std::max(y_lo + 1, gy0), yb = std::min(y_hi - 1, gy1);
    if (x_lo >= gx0) for (int y = ya; y <= yb; ++y) visit(x_lo, y);
    if (x_hi <= gx1) for (int y = ya; y <= yb; ++y) visit(x_hi, y);
  }
  return best;
}

}  // namespace nxtmap
