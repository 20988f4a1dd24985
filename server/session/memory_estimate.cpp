#include "server/session/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "server/explore/explore_options.h"
#include "server/mapping/grid_geometry.h"
#include "server/mapping/occupancy_grid.h"

namespace nxtmap {
namespace {

// What the heap adds to every block (glibc's malloc: one size word, 16-byte alignment).
constexpr std::uint64_t kHeapBlockBytes = 16;
// A pooled tile's control block beside its cells (std::allocate_shared: the vtable
// pointer, the two counts and the allocator's shared_ptr to the pool).
constexpr std::uint64_t kTileControlBytes = 32;
// Per map and sweep: the motion seeds, the weights, the resampling's sources and counts,
// the snapshot's pose and weight.
constexpr std::uint64_t kPerMapBookkeepingBytes = 64;

// Tiles [first, last] along one axis that cells [lo_m, hi_m] (world, may lie outside the
// grid) touch, one tile more on each side, clipped to the grid's `cells`.
std::uint64_t TilesAlong(double lo_m, double hi_m, double origin_m, double cell_m, int cells) {
  const double first_cell = std::floor((lo_m - origin_m) / cell_m);
  const double last_cell = std::floor((hi_m - origin_m) / cell_m);
  const double last_tile_in_grid =
      std::floor((cells - 1) / static_cast<double>(OccupancyGrid::kTileSize));
  const double first = std::max(0.0, std::floor(first_cell / OccupancyGrid::kTileSize) - 1.0);
  const double last =
      std::min(last_tile_in_grid, std::floor(last_cell / OccupancyGrid::kTileSize) + 1.0);
  return last < first ? 0 : static_cast<std::uint64_t>(last - first + 1.0);
}

}  // namespace

MemoryEstimate EstimateSessionMemory(const SessionOptions& options) {
  const GridGeometry grid =
      GridGeometry::Centred(options.explore.area.centre, options.mapping.grid);
  MemoryEstimate e;
  e.maps = options.mapping.map_count;
  e.width_cells = grid.width();
  e.height_cells = grid.height();
  const auto tiles = [](int cells) {
    return static_cast<std::uint64_t>((cells + OccupancyGrid::kTileSize - 1) /
                                      OccupancyGrid::kTileSize);
  };
  e.table_tiles = tiles(grid.width()) * tiles(grid.height());

  const AreaRect region = ExplorationRegion(options.explore);
  const double reach_m = options.mapping.sonar.range_m + options.mapping.sonar.error_m;
  const double res = grid.resolution_m();
  e.reachable_tiles = TilesAlong(region.MinX() - reach_m, region.MaxX() + reach_m, grid.origin().x,
                                 res, grid.width()) *
                      TilesAlong(region.MinY() - reach_m, region.MaxY() + reach_m, grid.origin().y,
                                 res, grid.height());

  const std::uint64_t table_bytes =
      e.table_tiles * sizeof(std::shared_ptr<OccupancyGrid::Tile>) + kHeapBlockBytes;
  const std::uint64_t tile_bytes =
      sizeof(OccupancyGrid::Tile) + kTileControlBytes + kHeapBlockBytes;
  e.per_map_bytes = 2 * (sizeof(Particle) + table_bytes) + e.reachable_tiles * tile_bytes +
                    kPerMapBookkeepingBytes;
  e.total_bytes = static_cast<std::uint64_t>(std::max(e.maps, 0)) * e.per_map_bytes;
  return e;
}

std::string BytesText(std::uint64_t bytes) {
  static constexpr const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (v >= 1024.0 && unit + 1 < std::size(kUnits)) {
    v /= 1024.0;
    ++unit;
  }
  char buf[32];
  if (unit == 0) {
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(buf, sizeof buf, v < 100.0 ? "%.1f %s" : "%.0f %s", v, kUnits[unit]);
  }
  return buf;
}

}  // namespace nxtmap
