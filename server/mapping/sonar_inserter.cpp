#include "server/mapping/sonar_inserter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "common/angle.h"
#include "server/mapping/fast_math.h"
#include "server/mapping/simd_lanes.h"

namespace nxtmap {
namespace {

// What ApplyReadingsToRow (cone_row_kernels.inc) needs of the sonar and of one reading.
struct ConeConstants {
  double half_angle_rad, inv_half_angle, p_max;
  const double* log_inv_c;  // FastLog's tables
  const double* log_log_c;
};
struct ConeAxis {
  double theta;      // acoustic axis, normalised
  double surface_m;  // outside beyond this distance (ReadingExtent)
  double free_m;     // free space nearer than this
};
struct RowStretch {
  int first, last;  // row cells, inclusive
};

// The inner loops, one text compiled once a lane type: the wide ones under their target
// pragma (only called when the CPU runs them, KernelsFor), in this file's anonymous
// namespace so that no inline function built for AVX reaches another file.
namespace scalar_kernels {
using Lanes = ScalarLanes;
#include "server/mapping/fast_math_lanes.inc"
#include "server/mapping/cone_row_kernels.inc"
}  // namespace scalar_kernels

#if NXTMAP_HAVE_X86_LANES
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2_kernels {
using Lanes = Avx2Lanes;
#include "server/mapping/fast_math_lanes.inc"
#include "server/mapping/cone_row_kernels.inc"
}  // namespace avx2_kernels
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl")
namespace avx512_kernels {
using Lanes = Avx512Lanes;
#include "server/mapping/fast_math_lanes.inc"
#include "server/mapping/cone_row_kernels.inc"
}  // namespace avx512_kernels
#pragma GCC pop_options
#endif

// The kernels of one SimdLevel.
struct Kernels {
  int width;
  decltype(&scalar_kernels::RowGeometry) row_geometry;
  decltype(&scalar_kernels::ApplyReadingsToRow) apply_readings;
};

Kernels KernelsFor(SimdLevel level) {
  if (level == SimdLevel::kBest) level = BestSimdLevel();
#if NXTMAP_HAVE_X86_LANES
  if (level == SimdLevel::kAvx512) {
    return {Avx512Lanes::kWidth, &avx512_kernels::RowGeometry, &avx512_kernels::ApplyReadingsToRow};
  }
  if (level == SimdLevel::kAvx2) {
    return {Avx2Lanes::kWidth, &avx2_kernels::RowGeometry, &avx2_kernels::ApplyReadingsToRow};
  }
#endif
  return {ScalarLanes::kWidth, &scalar_kernels::RowGeometry, &scalar_kernels::ApplyReadingsToRow};
}

// A reading of a group: its axis and reach, and where its cone lies as seen from the
// group's sensor position: the unit vectors of its two edges and its extent in y.
struct GroupReading {
  ConeAxis axis;
  bool wide;            // half-angle near or past 90 degrees: the cone is not a thin wedge
  Vec2 edge_lo, edge_hi;  // directions theta - beta and theta + beta
  double y_min, y_max;    // relative to the sensor, with slack
};

// Slack of the geometric bounds (rows and columns a cone can reach) against rounding; the
// exact per-cell test of ApplyReadingsToRow follows them.
constexpr double kEdgeSlack = 1e-9;
constexpr double kColumnSlack = 1e-6;  // of a cell

GroupReading MakeGroupReading(double theta, const ConeExtent& extent, double beta,
                              double resolution_m) {
  GroupReading r{{theta, extent.surface_m, extent.free_m}, beta >= 0.5 * kPi - 1e-6, {}, {}, 0, 0};
  const double reach = extent.surface_m;
  // The edges by rotating the axis by -/+ beta (bounds only: their rounding is covered by
  // the slack).
  const double c = std::cos(theta), s = std::sin(theta);
  const double cb = std::cos(beta), sb = std::sin(beta);
  r.edge_lo = {c * cb + s * sb, s * cb - c * sb};
  r.edge_hi = {c * cb - s * sb, s * cb + c * sb};
  // Whether the wedge holds straight up (+y) or down (-y): cross products with the edges.
  const bool up = r.edge_lo.x >= -kEdgeSlack && r.edge_hi.x <= kEdgeSlack;
  const bool down = r.edge_lo.x <= kEdgeSlack && r.edge_hi.x >= -kEdgeSlack;
  r.y_min = r.wide || down ? -reach : std::min({0.0, reach * r.edge_lo.y, reach * r.edge_hi.y});
  r.y_max = r.wide || up ? reach : std::max({0.0, reach * r.edge_lo.y, reach * r.edge_hi.y});
  r.y_min -= resolution_m;
  r.y_max += resolution_m;
  return r;
}

// The x extent (relative to the sensor) of the part of the cone on the line dy above the
// sensor, or lo > hi when the line misses it. The cone is a circular sector: its
// intersection with a line is a segment whose ends lie on the sector's edges or its arc.
struct Span {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Take(double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
};
Span ConeSpanOnRow(const GroupReading& r, double dy) {
  Span span;
  const double reach = r.axis.surface_m;
  const double h_sq = reach * reach - dy * dy;
  const double h = h_sq >= 0.0 ? std::sqrt(h_sq) : -1.0;
  if (r.wide) {
    if (h >= 0.0) {
      span.Take(-h);
      span.Take(h);
    }
    return span;
  }
  for (const Vec2& edge : {r.edge_lo, r.edge_hi}) {
    if (edge.y != 0.0) {
      const double t = dy / edge.y;
      if (t >= 0.0 && t <= reach) span.Take(t * edge.x);
    } else if (dy == 0.0) {  // the edge lies on the line
      span.Take(0.0);
      span.Take(reach * edge.x);
    }
  }
  if (h >= 0.0) {
    for (const double px : {-h, h}) {
      // Within the wedge from edge_lo counter-clockwise to edge_hi (less than pi wide).
      if (r.edge_lo.x * dy - r.edge_lo.y * px >= -kEdgeSlack &&
          px * r.edge_hi.y - dy * r.edge_hi.x >= -kEdgeSlack) {
        span.Take(px);
      }
    }
  }
  return span;
}

// Seed Algorithm 4 (docs/algorithms.md "Perception model") for readings that share the sensor
// position `apex`, row by row over the disc they can reach: the row's distances and
// bearings are computed once (as in the seed's loop: sqrt(dx^2 + dy^2), atan2(dy, dx),
// FastAtan2 being a few ulp from std::atan2) and serve each reading in turn, over the
// stretch of the row its cone can hold, so each cell gets exactly the seed's sequence of
// updates. The row's cells are read from their tiles once and written back (through
// MutableTile: allocated or cloned) only to tiles where a cell changed.
void InsertGroup(OccupancyGrid& grid, Vec2 apex, std::span<const GroupReading> readings,
                 const SonarOptions& options, const Kernels& kernels) {
  double reach_m = -1.0;
  for (const GroupReading& r : readings) reach_m = std::max(reach_m, r.axis.surface_m);
  if (reach_m < 0.0) return;

  const GridGeometry& geometry = grid.geometry();
  const double resolution = geometry.resolution_m(), inv_resolution = 1.0 / resolution;
  const double origin_x = geometry.origin().x;
  const double reach_sq = reach_m * reach_m * (1.0 + kEdgeSlack);
  const FastLog& log = FastLog::Get();
  const ConeConstants cone{options.half_angle_rad, 1.0 / options.half_angle_rad, options.p_max,
                           log.inv_c(), log.log_c()};
  const double inv_range = 1.0 / options.range_m;

  // One row of the disc: 2 reach / resolution cells and the WorldToCell margins, and room
  // for a block of lanes past its last cell.
  const int max_cells = static_cast<int>(std::ceil(2.0 * reach_m * inv_resolution)) + 6;
  const int capacity = std::min(max_cells, geometry.width()) + kernels.width;
  std::vector<double> buffer(3 * static_cast<std::size_t>(capacity));
  double* distance = buffer.data();
  double* bearing = distance + capacity;
  double* by_distance = bearing + capacity;
  std::vector<float> values(static_cast<std::size_t>(capacity));
  std::vector<ConeAxis> axes(readings.size());
  std::vector<RowStretch> stretches(readings.size());

  const int y0 = std::max(geometry.WorldToCell({0.0, apex.y - reach_m}).y - 1, 0);
  const int y1 = std::min(geometry.WorldToCell({0.0, apex.y + reach_m}).y + 1, geometry.height() - 1);
  for (int y = y0; y <= y1; ++y) {
    const double dy = geometry.CellCentre({0, y}).y - apex.y;
    const double h_sq = reach_sq - dy * dy;
    if (h_sq < 0.0) continue;
    const double h = std::sqrt(h_sq);
    const int x0 = std::max(geometry.WorldToCell({apex.x - h, 0.0}).x - 1, 0);
    const int x1 = std::min(geometry.WorldToCell({apex.x + h, 0.0}).x + 1, geometry.width() - 1);
    if (x0 > x1) continue;

    // The readings whose cones reach this row, and the stretch of it each can hold.
    int hits = 0, lo = x1, hi = x0;
    for (const GroupReading& r : readings) {
      if (!(r.axis.surface_m >= 0.0) || dy < r.y_min || dy > r.y_max) continue;
      const Span span = ConeSpanOnRow(r, dy);
      if (!(span.lo <= span.hi)) continue;
      // The columns whose centres, origin + (x + 0.5) * resolution, lie within the span.
      const int first = std::max(
          static_cast<int>(std::ceil((apex.x + span.lo - origin_x) * inv_resolution - 0.5 - kColumnSlack)), x0);
      const int last = std::min(
          static_cast<int>(std::floor((apex.x + span.hi - origin_x) * inv_resolution - 0.5 + kColumnSlack)), x1);
      if (first > last) continue;
      axes[static_cast<std::size_t>(hits)] = r.axis;
      stretches[static_cast<std::size_t>(hits)] = {first - x0, last - x0};
      lo = std::min(lo, first);
      hi = std::max(hi, last);
      ++hits;
    }
    if (hits == 0) continue;

    // Only the cells some cone can hold: lo..hi of the row's x0..x1.
    kernels.row_geometry(origin_x, resolution, lo, hi - lo + 1, apex.x, dy, options.range_m, inv_range,
                         distance + (lo - x0), bearing + (lo - x0), by_distance + (lo - x0));
    if (dy == 0.0) {  // the cell whose centre is the sensor's: atan2(0, 0)
      for (int x = lo; x <= hi; ++x) {
        const double dx = geometry.CellCentre({x, y}).x - apex.x;
        if (dx == 0.0) bearing[x - x0] = FastAtan2(dy, dx);
      }
    }
    for (int x = lo; x <= hi;) {  // the row's cells, tile by tile
      const int end = std::min(((x >> OccupancyGrid::kTileBits) + 1) << OccupancyGrid::kTileBits, hi + 1);
      const OccupancyGrid::Tile* tile = grid.TileAt(OccupancyGrid::TileOf({x, y}));
      float* out = values.data() + (x - x0);
      if (tile == nullptr) {
        std::fill(out, out + (end - x), 0.0f);
      } else {
        std::memcpy(out, tile->data() + OccupancyGrid::LocalIndex({x, y}),
                    static_cast<std::size_t>(end - x) * sizeof(float));
      }
      x = end;
    }
    kernels.apply_readings(cone, axes.data(), stretches.data(), hits, distance, bearing, by_distance,
                           values.data(), kLogOddsBound);

    for (int x = lo; x <= hi;) {  // write back the tiles whose cells changed
      const int end = std::min(((x >> OccupancyGrid::kTileBits) + 1) << OccupancyGrid::kTileBits, hi + 1);
      const OccupancyGrid::TileIndex t = OccupancyGrid::TileOf({x, y});
      const OccupancyGrid::Tile* tile = grid.TileAt(t);
      const float* in = values.data() + (x - x0);
      const std::size_t bytes = static_cast<std::size_t>(end - x) * sizeof(float);
      const int local = OccupancyGrid::LocalIndex({x, y});
      const bool changed = tile == nullptr
                               ? std::any_of(in, in + (end - x), [](float v) { return v != 0.0f || std::signbit(v); })
                               : std::memcmp(in, tile->data() + local, bytes) != 0;
      if (changed) std::memcpy(grid.MutableTile(t).data() + local, in, bytes);
      x = end;
    }
  }
}

}  // namespace

bool CpuRuns(SimdLevel level) {
#if NXTMAP_HAVE_X86_LANES
  switch (level) {
    case SimdLevel::kAvx2:
      return __builtin_cpu_supports("avx2");
    case SimdLevel::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
    default:
      return true;
  }
#else
  return level == SimdLevel::kScalar || level == SimdLevel::kBest;
#endif
}

SimdLevel BestSimdLevel() {
  for (const SimdLevel level : {SimdLevel::kAvx512, SimdLevel::kAvx2}) {
    if (CpuRuns(level)) return level;
  }
  return SimdLevel::kScalar;
}

void InsertReading(OccupancyGrid& grid, const Pose2& sensor_pose,
                   const std::optional<double>& range_m, const SonarOptions& options) {
  const ConeReading reading{sensor_pose, range_m};
  InsertReadings(grid, {&reading, 1}, options);
}

// Groups runs of readings with the same sensor position (bit for bit, so that distances
// and bearings are exactly those each reading alone would get).
void InsertReadings(OccupancyGrid& grid, std::span<const ConeReading> readings,
                    const SonarOptions& options, SimdLevel level) {
  const Kernels kernels = KernelsFor(level);
  std::vector<GroupReading> group;
  group.reserve(readings.size());
  std::size_t i = 0;
  while (i < readings.size()) {
    const Vec2 apex{readings[i].sensor_pose.x, readings[i].sensor_pose.y};
    group.clear();
    while (i < readings.size() && readings[i].sensor_pose.x == apex.x &&
           readings[i].sensor_pose.y == apex.y) {
      group.push_back(MakeGroupReading(NormaliseAngle(readings[i].sensor_pose.theta),
                                       ReadingExtent(readings[i].range_m, options),
                                       options.half_angle_rad, grid.geometry().resolution_m()));
      ++i;
    }
    if (group.empty()) {  // a NaN position matches nothing, not even itself: no cell is in its cone
      ++i;
      continue;
    }
    InsertGroup(grid, apex, group, options, kernels);
  }
}

}  // namespace nxtmap
