#include "server/mapping/sonar_inserter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/angle.h"
#include "server/mapping/fast_math.h"

namespace nxtmap {
namespace {

// Cones at least this wide take the plain per-cell path (the wedge test below assumes a
// convex sector well inside a half-plane).
constexpr double kNarrowConeLimitRad = DegToRad(80.0);

// The interval [lo, hi] of dx (relative to the apex) where the row at height dy meets the
// sector of radius r between the unit edge directions `right` (theta - beta) and `left`
// (theta + beta); empty when lo > hi.
struct Interval {
  double lo, hi;
};

Interval RowInterval(double dy, double r, Vec2 right, Vec2 left) {
  const double h_sq = r * r - dy * dy;
  if (h_sq < 0.0) return {1.0, -1.0};
  const double h = std::sqrt(h_sq);
  Interval in{-h, h};
  // Inside the wedge: cross(right, v) >= 0 and cross(v, left) >= 0, with v = (dx, dy); each
  // is a * dx + b >= 0.
  const auto clip = [&in](double a, double b) {
    if (a > 0.0) {
      in.lo = std::max(in.lo, -b / a);
    } else if (a < 0.0) {
      in.hi = std::min(in.hi, -b / a);
    } else if (b < 0.0) {
      in = {1.0, -1.0};
    }
  };
  clip(-right.y, right.x * dy);
  clip(left.y, -left.x * dy);
  return in;
}

// Adds `delta` to a cell, making its tile writable on first use; `tile` caches the tile.
struct TileWriter {
  OccupancyGrid& grid;
  OccupancyGrid::Tile* tile = nullptr;
  int tile_x = std::numeric_limits<int>::min(), tile_y = 0;
  void Add(CellIndex c, double delta) {
    const OccupancyGrid::TileIndex t = OccupancyGrid::TileOf(c);
    if (tile == nullptr || t.x != tile_x || t.y != tile_y) {
      tile = &grid.MutableTile(t);
      tile_x = t.x;
      tile_y = t.y;
    }
    OccupancyGrid::AddToCell(*tile, c, delta);
  }
};

}  // namespace

// Seed Algorithm 4 (algorithms.md "Perception model") restricted to the cells that can be
// in the cone. Each row of cells is cut to the stretch that meets the cone sector (one cell
// of slack each side), and each remaining cell gets the seed loop's test and update:
// distance as in ToConePoint, the angle off the axis as atan(across / along) (FastAtan, a
// few ulp from the seed's atan2 difference), then ConeLogOddsUpdate. A cell outside the
// sector has update 0, so skipping it changes nothing.
void InsertReading(OccupancyGrid& grid, const Pose2& sensor_pose,
                   const std::optional<double>& range_m, const SonarOptions& options) {
  const bool no_echo = IsNoEcho(range_m, options);
  const double radius_m = no_echo ? options.range_m : *range_m + options.error_m;
  if (!(radius_m >= 0.0)) return;
  const GridGeometry& geometry = grid.geometry();
  const double beta = options.half_angle_rad;
  TileWriter writer{grid};

  if (!(beta < kNarrowConeLimitRad)) {
    // Wide cones: every cell of the disc's bounding box, with the exact ToConePoint.
    const CellIndex lo = geometry.WorldToCell({sensor_pose.x - radius_m, sensor_pose.y - radius_m});
    const CellIndex hi = geometry.WorldToCell({sensor_pose.x + radius_m, sensor_pose.y + radius_m});
    for (int y = std::max(lo.y, 0); y <= std::min(hi.y, geometry.height() - 1); ++y) {
      for (int x = std::max(lo.x, 0); x <= std::min(hi.x, geometry.width() - 1); ++x) {
        const ConePoint p = ToConePoint(sensor_pose, geometry.CellCentre({x, y}));
        const double delta = ConeLogOddsUpdate(p.distance_m, p.angle_off_axis_rad, range_m, options);
        if (delta != 0.0) writer.Add({x, y}, delta);
      }
    }
    return;
  }

  const double axis_x = std::cos(sensor_pose.theta), axis_y = std::sin(sensor_pose.theta);
  const Vec2 right{std::cos(sensor_pose.theta - beta), std::sin(sensor_pose.theta - beta)};
  const Vec2 left{std::cos(sensor_pose.theta + beta), std::sin(sensor_pose.theta + beta)};
  // The rows the sector spans: its apex, arc ends and (when inside the cone) the arc's
  // top and bottom; one row of slack each side.
  double min_dy = 0.0, max_dy = 0.0;
  for (const Vec2& e : {right, left}) {
    min_dy = std::min(min_dy, radius_m * e.y);
    max_dy = std::max(max_dy, radius_m * e.y);
  }
  if (std::abs(AngleDiff(kPi / 2, sensor_pose.theta)) <= beta) max_dy = radius_m;
  if (std::abs(AngleDiff(-kPi / 2, sensor_pose.theta)) <= beta) min_dy = -radius_m;
  const int y0 = std::max(geometry.WorldToCell({0.0, sensor_pose.y + min_dy}).y - 1, 0);
  const int y1 = std::min(geometry.WorldToCell({0.0, sensor_pose.y + max_dy}).y + 1,
                          geometry.height() - 1);
  const ConeExtent extent = ReadingExtent(range_m, options);
  const ConeCertaintyModel certainty(options);
  // atan(across / along) is needed exactly only up to beta; beyond this it only has to
  // exceed beta, so larger ratios are cut here (for cones up to 20 degrees this keeps the
  // angle on FastAtanSmall's division-free range).
  const double max_ratio = std::tan(std::min(beta + DegToRad(1.0), kNarrowConeLimitRad));
  constexpr double kTinyAlong = 1e-300;

  // Three passes: gather the cells of every row's stretch; compute every cell's update in
  // one long loop (so the chain sqrt, atan, eq. 3.3, log of one cell overlaps the next
  // ones); write the non-zero updates tile by tile.
  struct Candidate {
    CellIndex cell;
    double dx, dy;
  };
  thread_local std::vector<Candidate> candidates;
  thread_local std::vector<double> deltas;
  candidates.clear();
  for (int y = y0; y <= y1; ++y) {
    const double dy = geometry.CellCentre({0, y}).y - sensor_pose.y;
    const Interval in = RowInterval(dy, radius_m, right, left);
    if (in.lo > in.hi) continue;
    const int x_first = std::max(geometry.WorldToCell({sensor_pose.x + in.lo, 0.0}).x - 1, 0);
    const int x_last =
        std::min(geometry.WorldToCell({sensor_pose.x + in.hi, 0.0}).x + 1, geometry.width() - 1);
    for (int x = x_first; x <= x_last; ++x) {
      candidates.push_back({{x, y}, geometry.CellCentre({x, y}).x - sensor_pose.x, dy});
    }
  }
  deltas.resize(candidates.size());

  const auto compute = [&](auto atan_of_ratio) {
    const std::size_t n = candidates.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = candidates[i].dx, dy = candidates[i].dy;
      const double along = dx * axis_x + dy * axis_y;
      const double across = std::abs(dy * axis_x - dx * axis_y);
      // Behind the sensor (along <= 0) the ratio is huge or inf and is cut to max_ratio.
      const double ratio = std::min(across / std::max(along, kTinyAlong), max_ratio);
      const double angle = along > 0.0 ? atan_of_ratio(ratio) : kPi;
      const double distance = std::sqrt(dx * dx + dy * dy);
      // ClassifyConePoint and ConeLogOddsUpdate, as selects rather than branches.
      const bool inside = angle <= beta && distance <= extent.surface_m;
      if (!inside) {  // ~1 candidate in 5, at the stretch ends: skip the log
        deltas[i] = 0.0;
        continue;
      }
      const double odds = SurfaceLogOdds(certainty(distance, angle));
      deltas[i] = distance < extent.free_m ? -odds : odds;
    }
  };
  if (max_ratio <= kFastAtanSmallMax) {
    compute([](double t) { return FastAtanSmall(t); });
  } else {
    compute([](double t) { return FastAtan(t); });
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (deltas[i] != 0.0) writer.Add(candidates[i].cell, deltas[i]);
  }
}

}  // namespace nxtmap
