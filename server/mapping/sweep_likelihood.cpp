#include "server/mapping/sweep_likelihood.h"

#include <algorithm>
#include <cmath>

namespace nxtmap {

static_assert(kLogOddsBound == 20.0, "the likelihood's tables span the log-odds bound");

SweepScorer::SweepScorer(const SweepEvidence& evidence, const LikelihoodOptions& options)
    : evidence_(evidence), options_(options) {
  for (int k = 0; k < kTableSize; ++k) {
    const double l = static_cast<double>(k - 20 * kStepsPerUnit) / kStepsPerUnit;
    const double p = LogOddsToProbability(l);
    log_free_[static_cast<std::size_t>(k)] = std::log(1.0 - (1.0 - options.free_floor) * p);
    log_arc_[static_cast<std::size_t>(k)] = std::log(options.arc_floor + (1.0 - options.arc_floor) * p);
  }
  unknown_index_ = 20 * kStepsPerUnit;
}

int SweepScorer::TableIndex(float log_odds) const {
  // Cells hold |L| <= 20, so the shifted value is >= 0.5 and truncation rounds it (no libm
  // call in the innermost loop).
  const double shifted = (static_cast<double>(log_odds) + 20.0) * kStepsPerUnit + 0.5;
  return std::clamp(static_cast<int>(shifted), 0, kTableSize - 1);
}

double SweepScorer::LogLikelihood(const OccupancyGrid& grid, const Pose2& map_pose) const {
  const GridGeometry& g = grid.geometry();
  const double c = std::cos(map_pose.theta), s = std::sin(map_pose.theta);
  const double inv = 1.0 / g.resolution_m();
  const double ox = (map_pose.x - g.origin().x) * inv, oy = (map_pose.y - g.origin().y) * inv;
  const auto& points = evidence_.points();
  // The table index of the cell under sweep-frame point k.
  const auto index_at = [&](std::size_t k) {
    const Vec2 p = points[k].position;
    // Truncation is floor here: anything below 0 is outside the grid anyway.
    const double fx = ox + (c * p.x - s * p.y) * inv;
    const double fy = oy + (s * p.x + c * p.y) * inv;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < g.width() && fy < g.height())) return unknown_index_;
    const CellIndex cell{static_cast<int>(fx), static_cast<int>(fy)};
    const OccupancyGrid::Tile* tile = grid.TileAt(OccupancyGrid::TileOf(cell));
    if (tile == nullptr) return unknown_index_;
    return TableIndex((*tile)[static_cast<std::size_t>(OccupancyGrid::LocalIndex(cell))]);
  };
  double total = 0.0;
  for (const ReadingPoints& rp : evidence_.reading_points()) {
    if (rp.arc_count > 0 && rp.arc_weight > 0.0) {
      // P(occ) rises with the table index, so the likeliest arc point has the largest.
      int best = 0;
      for (std::size_t k = rp.first_arc; k < rp.first_arc + rp.arc_count; ++k) {
        best = std::max(best, index_at(k));
      }
      total += rp.arc_weight * log_arc_[static_cast<std::size_t>(best)];
    }
    double free_sum = 0.0;
    for (std::size_t k = rp.first_free; k < rp.first_free + rp.free_count; ++k) {
      free_sum += log_free_[static_cast<std::size_t>(index_at(k))];
    }
    total += rp.free_weight * free_sum;
  }
  return total;
}

}  // namespace nxtmap
