#include "server/mapping/sonar_inserter.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/angle.h"
#include "server/mapping/fast_math.h"

namespace nxtmap {
namespace {

// Readings handled in one pass over their common disc (one bit each in a bearing bin).
constexpr std::size_t kMaxGroup = 32;
// Bearing bins over (-pi, pi]: each lists the readings whose cone can hold a bearing in it.
constexpr int kBearingBins = 256;
constexpr double kBinsPerRad = kBearingBins / (2.0 * kPi);
// Slack of the bins and the disc test against rounding; the exact tests follow them.
constexpr double kBinSlackRad = 1e-9;
constexpr double kDiscSlack = 1e-9;

// Truncation is floor here: bearing + pi >= 0 (FastAtan2 is within [-pi, pi]).
int BearingBin(double bearing_rad) {
  const int bin = static_cast<int>((bearing_rad + kPi) * kBinsPerRad);
  return bin < kBearingBins ? bin : kBearingBins - 1;
}

// A reading of a group: its axis and how far its cone reaches (seed Algorithm 4, lines
// 2-3; ReadingExtent).
struct GroupReading {
  double theta;
  double surface_m;
  double free_m;
};

// The cells of one tile at a time: read through the tile as it is, written through
// MutableTile (allocated or cloned) only when a cell gets an update.
class TileCursor {
 public:
  explicit TileCursor(OccupancyGrid& grid) : grid_(grid) {}
  OccupancyGrid::Cell Read(CellIndex c) {
    const OccupancyGrid::TileIndex t = OccupancyGrid::TileOf(c);
    if (t.x != tile_x_ || t.y != tile_y_) {
      tile_x_ = t.x;
      tile_y_ = t.y;
      read_ = grid_.TileAt(t);
      write_ = nullptr;
    }
    return read_ == nullptr ? 0.0f : (*read_)[static_cast<std::size_t>(OccupancyGrid::LocalIndex(c))];
  }
  // After Read(c).
  void Write(CellIndex c, OccupancyGrid::Cell value) {
    if (write_ == nullptr) read_ = write_ = &grid_.MutableTile(OccupancyGrid::TileOf(c));
    (*write_)[static_cast<std::size_t>(OccupancyGrid::LocalIndex(c))] = value;
  }

 private:
  OccupancyGrid& grid_;
  const OccupancyGrid::Tile* read_ = nullptr;
  OccupancyGrid::Tile* write_ = nullptr;
  int tile_x_ = std::numeric_limits<int>::min(), tile_y_ = 0;
};

// Seed Algorithm 4 (algorithms.md "Perception model") for readings that share the sensor
// position `apex`: every cell within the largest reach is visited once; its distance and
// bearing (as in the seed's loop: sqrt(dx^2 + dy^2), atan2(dy, dx), FastAtan2 being a few
// ulp from std::atan2) serve every reading whose cone can hold that bearing, in reading
// order, so each cell gets exactly the seed's sequence of updates. A cell outside every
// cone has update 0, so skipping it changes nothing.
void InsertGroup(OccupancyGrid& grid, Vec2 apex, std::span<const GroupReading> readings,
                 const SonarOptions& options) {
  double reach_m = -1.0;
  std::array<std::uint32_t, kBearingBins> bins{};
  const double beta = options.half_angle_rad;
  for (std::size_t k = 0; k < readings.size(); ++k) {
    if (!(readings[k].surface_m >= 0.0)) continue;  // e.g. v + e < 0: an empty cone
    reach_m = std::max(reach_m, readings[k].surface_m);
    const double lo = readings[k].theta - beta - kBinSlackRad;
    const double hi = readings[k].theta + beta + kBinSlackRad;
    if (hi - lo >= 2.0 * kPi - 2.0 / kBinsPerRad) {
      for (std::uint32_t& bin : bins) bin |= std::uint32_t{1} << k;
      continue;
    }
    const int first = static_cast<int>(std::floor((lo + kPi) * kBinsPerRad));
    const int last = static_cast<int>(std::floor((hi + kPi) * kBinsPerRad));
    for (int j = first; j <= last; ++j) {
      bins[static_cast<std::size_t>(((j % kBearingBins) + kBearingBins) % kBearingBins)] |=
          std::uint32_t{1} << k;
    }
  }
  if (reach_m < 0.0) return;

  const GridGeometry& geometry = grid.geometry();
  const double reach_sq = reach_m * reach_m * (1.0 + kDiscSlack);
  const double inv_range = 1.0 / options.range_m, inv_beta = 1.0 / beta;
  const double p_max = options.p_max;
  const FastLog& log = FastLog::Get();
  TileCursor cursor(grid);

  const int y0 = std::max(geometry.WorldToCell({0.0, apex.y - reach_m}).y - 1, 0);
  const int y1 = std::min(geometry.WorldToCell({0.0, apex.y + reach_m}).y + 1, geometry.height() - 1);
  for (int y = y0; y <= y1; ++y) {
    const double dy = geometry.CellCentre({0, y}).y - apex.y;
    const double h_sq = reach_sq - dy * dy;
    if (h_sq < 0.0) continue;
    const double h = std::sqrt(h_sq);
    const int x0 = std::max(geometry.WorldToCell({apex.x - h, 0.0}).x - 1, 0);
    const int x1 = std::min(geometry.WorldToCell({apex.x + h, 0.0}).x + 1, geometry.width() - 1);
    for (int x = x0; x <= x1; ++x) {
      const double dx = geometry.CellCentre({x, y}).x - apex.x;
      const double d_sq = dx * dx + dy * dy;
      if (d_sq > reach_sq) continue;
      const double distance = std::sqrt(d_sq);
      const double bearing = FastAtan2(dy, dx);
      // Eq. 3.3's distance term, shared by the readings.
      const double by_distance = 0.5 + (options.range_m - distance) * inv_range * 0.25;
      // The cell's value through the updates (OccupancyGrid::AddToCell each), written once.
      const CellIndex c{x, y};
      OccupancyGrid::Cell value = cursor.Read(c);
      bool changed = false;
      for (std::uint32_t mask = bins[static_cast<std::size_t>(BearingBin(bearing))]; mask != 0;
           mask &= mask - 1) {
        const GroupReading& r = readings[static_cast<std::size_t>(std::countr_zero(mask))];
        // |NormaliseAngle(bearing - theta)|: the difference is within (-2 pi, 2 pi).
        double off = bearing - r.theta;
        off = off <= -kPi ? off + 2.0 * kPi : off;
        off = off > kPi ? off - 2.0 * kPi : off;
        const double angle = std::abs(off);
        if (!(angle <= beta && distance <= r.surface_m)) continue;  // ClassifyConePoint
        // ConeCertainty (via reciprocals, as ConeCertaintyModel) and SurfaceLogOdds; an
        // update of 0 (s = 0.5) leaves the cell as it is.
        double s = by_distance + (beta - angle) * inv_beta * 0.25;
        s = s < 0.5 ? 0.5 : (s > p_max ? p_max : s);
        const double odds = log(s / (1.0 - s));
        changed |= odds != 0.0;
        const double v = static_cast<double>(value) + (distance < r.free_m ? -odds : odds);
        value = static_cast<OccupancyGrid::Cell>(
            v > kLogOddsBound ? kLogOddsBound : (v < -kLogOddsBound ? -kLogOddsBound : v));
      }
      if (changed) cursor.Write(c, value);
    }
  }
}

}  // namespace

void InsertReading(OccupancyGrid& grid, const Pose2& sensor_pose,
                   const std::optional<double>& range_m, const SonarOptions& options) {
  const ConeReading reading{sensor_pose, range_m};
  InsertReadings(grid, {&reading, 1}, options);
}

// Groups runs of readings with the same sensor position (bit for bit, so that distances
// and bearings are exactly those each reading alone would get), at most kMaxGroup each.
void InsertReadings(OccupancyGrid& grid, std::span<const ConeReading> readings,
                    const SonarOptions& options) {
  std::array<GroupReading, kMaxGroup> group;
  std::size_t i = 0;
  while (i < readings.size()) {
    const Vec2 apex{readings[i].sensor_pose.x, readings[i].sensor_pose.y};
    std::size_t n = 0;
    while (i < readings.size() && n < kMaxGroup && readings[i].sensor_pose.x == apex.x &&
           readings[i].sensor_pose.y == apex.y) {
      const ConeExtent extent = ReadingExtent(readings[i].range_m, options);
      group[n++] = {NormaliseAngle(readings[i].sensor_pose.theta), extent.surface_m, extent.free_m};
      ++i;
    }
    if (n == 0) {  // a NaN position matches nothing, not even itself: no cell is in its cone
      ++i;
      continue;
    }
    InsertGroup(grid, apex, {group.data(), n}, options);
  }
}

}  // namespace nxtmap
