#include "server/mapping/evidence_inserter.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "server/mapping/perception_model.h"

namespace nxtmap {
namespace {

// The cell range [lo, hi] of the grid covering the box `b`, clipped to the grid.
struct CellBox {
  int x0, y0, x1, y1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};
CellBox Clip(const GridGeometry& g, const Bounds& b) {
  const CellIndex lo = g.WorldToCell(b.min);
  const CellIndex hi = g.WorldToCell(b.max);
  return {std::max(0, lo.x), std::max(0, lo.y), std::min(g.width() - 1, hi.x),
          std::min(g.height() - 1, hi.y)};
}

}  // namespace

void InsertFreeRaster(OccupancyGrid& grid, const Pose2& map_pose, const SweepEvidence& evidence) {
  if (evidence.raster_width() == 0) return;
  const GridGeometry& g = grid.geometry();
  const double cell = evidence.cell_m();
  // The raster's corners in the map give the box of map cells to visit.
  const Vec2 o = evidence.raster_origin();
  const double w = evidence.raster_width() * cell;
  const double h = evidence.raster_height() * cell;
  Bounds box{TransformPoint(map_pose, o), TransformPoint(map_pose, o)};
  for (const Vec2 corner : {Vec2{o.x + w, o.y}, Vec2{o.x, o.y + h}, Vec2{o.x + w, o.y + h}}) {
    const Vec2 p = TransformPoint(map_pose, corner);
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
  }
  const CellBox cells = Clip(g, box);
  if (cells.empty()) return;
  // A map cell's centre in the raster's cell units is affine in (x, y): stepping one map
  // cell along x or y adds a fixed vector.
  const Pose2 to_sweep = Inverse(map_pose);
  const double c = std::cos(to_sweep.theta), s = std::sin(to_sweep.theta);
  const double res = g.resolution_m();
  const double inv = 1.0 / cell;
  const Vec2 step_x{c * res * inv, s * res * inv};
  const int rw = evidence.raster_width(), rh = evidence.raster_height();
  constexpr int kTile = OccupancyGrid::kTileSize;
  for (int ty = cells.y0 / kTile; ty <= cells.y1 / kTile; ++ty) {
    for (int tx = cells.x0 / kTile; tx <= cells.x1 / kTile; ++tx) {
      OccupancyGrid::Tile* tile = nullptr;  // made writable on its first update only
      const int y_lo = std::max(cells.y0, ty * kTile), y_hi = std::min(cells.y1, ty * kTile + kTile - 1);
      const int x_lo = std::max(cells.x0, tx * kTile), x_hi = std::min(cells.x1, tx * kTile + kTile - 1);
      for (int y = y_lo; y <= y_hi; ++y) {
        const Vec2 first = TransformPoint(to_sweep, g.CellCentre({x_lo, y}));
        double u = (first.x - o.x) * inv, v = (first.y - o.y) * inv;
        for (int x = x_lo; x <= x_hi; ++x, u += step_x.x, v += step_x.y) {
          if (!(u >= 0.0 && v >= 0.0 && u < rw && v < rh)) continue;
          const float l = evidence.FreeAt(static_cast<int>(u), static_cast<int>(v));
          if (l == 0.0f) continue;
          if (tile == nullptr) tile = &grid.MutableTile({tx, ty});
          OccupancyGrid::AddToCell(*tile, {x, y}, static_cast<double>(l));
        }
      }
    }
  }
}

void InsertArc(OccupancyGrid& grid, const Pose2& map_pose, const EvidenceArc& arc,
               const BeamModelOptions& options) {
  const GridGeometry& g = grid.geometry();
  const Pose2 sensor = Compose(map_pose, arc.sensor_pose);
  const double r = arc.true_range_m;
  const double band = options.band_sigmas * RangeSigma(r, options);
  const CellBox cells = Clip(g, SectorBounds(sensor, std::max(0.0, r - band), r + band,
                                             options.half_angle_rad));
  if (cells.empty()) return;
  struct Candidate {
    CellIndex cell;
    double profile;
    double p_occ;
  };
  std::vector<Candidate> arc_cells;
  double best = 0.0;
  double total = 0.0;  // of p_occ * profile
  // The cone test by the cosine of the angle off the axis, and the angle itself only when
  // the prior needs it: no atan2 per cell.
  const double axis_x = std::cos(sensor.theta), axis_y = std::sin(sensor.theta);
  const double cos_half_angle = std::cos(options.half_angle_rad);
  const double inner = std::max(0.0, r - band), outer = r + band;
  for (int y = cells.y0; y <= cells.y1; ++y) {
    for (int x = cells.x0; x <= cells.x1; ++x) {
      const Vec2 centre = g.CellCentre({x, y});
      const double dx = centre.x - sensor.x, dy = centre.y - sensor.y;
      const double along = dx * axis_x + dy * axis_y;
      if (along <= 0.0) continue;
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d < inner || d > outer || along <= d * cos_half_angle) continue;
      // No fading toward the cone's edge here: a wall at an angle answers from the edge.
      double profile = ArcProfile(d, r, options);
      if (options.arc_edge_weight < 1.0) {
        profile *= ArcAnglePrior(std::acos(std::min(1.0, along / d)), options);
      }
      if (profile <= 0.0) continue;
      const double p = grid.Probability({x, y});
      arc_cells.push_back({{x, y}, profile, p});
      best = std::max(best, p * profile);
      total += p * profile;
    }
  }
  if (arc_cells.empty() || !(best > 0.0)) return;
  double scale = options.occupied_log_odds * arc.weight * RangeReliability(r, options);
  if (options.arc_spread_cells > 0.0) {
    const double equally_likely = total / best;  // n = sum(q) / q_best
    scale *= std::min(1.0, options.arc_spread_cells / equally_likely);
  }
  for (const Candidate& a : arc_cells) {
    const double share = a.p_occ * a.profile / best;
    const double weight = options.arc_sharpness == 1.0 ? share : std::pow(share, options.arc_sharpness);
    grid.AddLogOdds(a.cell, scale * weight);
  }
}

void InsertSweepEvidence(OccupancyGrid& grid, const Pose2& map_pose, const SweepEvidence& evidence) {
  InsertFreeRaster(grid, map_pose, evidence);
  for (const EvidenceArc& arc : evidence.arcs()) InsertArc(grid, map_pose, arc, evidence.options());
}

}  // namespace nxtmap
