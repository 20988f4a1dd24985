#pragma once
// Literal reference implementations of seed Algorithms 3 and 4 (docs/algorithms.md "Map
// weighting" and "Perception model"): whole-grid loops, written out as the seed wrote them
// and independent of the library's fast versions. For tests and benchmarks only; not part
// of nxtmap_mapping.

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/angle.h"
#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"

namespace nxtmap::reference {

// Seed Algorithm 4, APPLY_READING(m[o], m[p], v), for the sensor pose `p`; a no-echo
// reading (nullopt or v >= R) is free out to R with no surface.
inline void ApplyReading(OccupancyGrid& grid, const Pose2& p, const std::optional<double>& v,
                         const SonarOptions& o) {
  const bool no_echo = !v.has_value() || *v >= o.range_m;
  const double surf = no_echo ? o.range_m : *v + o.error_m;
  const double free = no_echo ? o.range_m + 1.0 : *v - o.error_m;
  const double range = o.range_m, beta = o.half_angle_rad;
  const GridGeometry& g = grid.geometry();
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const CellIndex c{x, y};
      const Vec2 centre = g.CellCentre(c);
      const double dx = centre.x - p.x, dy = centre.y - p.y;
      const double dis = std::sqrt(dx * dx + dy * dy);
      const double ang = std::abs(NormaliseAngle(std::atan2(dy, dx) - p.theta));
      if (ang <= beta && dis <= surf) {
        // eq. 3.3 as reconstructed, clamped to [0.5, p_max].
        const double s = std::clamp(
            0.5 + ((range - dis) / range + (beta - ang) / beta) / 4.0, 0.5, o.p_max);
        double pocc, pemp;
        if (dis < free) {
          pemp = s;
          pocc = 1.0 - pemp;
        } else {
          pocc = s;
          pemp = 1.0 - pocc;
        }
        const double iocc = 0.5;
        grid.AddLogOdds(c, std::log(pocc) - std::log(pemp) - std::log(iocc) + std::log(1.0 - iocc));
      }
    }
  }
}

// Seed Algorithm 3, WEIGHT_READING(m[o], m[p], v), for the sensor pose `p` and an echo v.
inline double WeightReading(const OccupancyGrid& grid, const Pose2& p, double v, double sigma_m) {
  const double x = p.x + v * std::cos(p.theta);
  const double y = p.y + v * std::sin(p.theta);
  double weight = 0.0;
  const GridGeometry& g = grid.geometry();
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      const CellIndex c{cx, cy};
      const Vec2 centre = g.CellCentre(c);
      const double d = std::hypot(centre.x - x, centre.y - y);
      const double w = std::exp(-d * d / (2.0 * sigma_m * sigma_m)) *
                       (1.0 - 1.0 / (1.0 + std::exp(grid.LogOdds(c))));
      if (w > weight) weight = w;
    }
  }
  return weight;
}

}  // namespace nxtmap::reference
