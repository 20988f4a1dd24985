#include "server/mapping/occupancy_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>

#include "common/check.h"

namespace nxtmap {

double LogOddsToProbability(double log_odds) { return 1.0 - 1.0 / (1.0 + std::exp(log_odds)); }

double ProbabilityToLogOdds(double p) { return std::log(p / (1.0 - p)); }

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry, std::shared_ptr<TilePool> pool)
    : geometry_(geometry),
      tiles_x_((geometry.width() + kTileSize - 1) >> kTileBits),
      tiles_y_((geometry.height() + kTileSize - 1) >> kTileBits),
      tiles_(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_)),
      pool_(std::move(pool)) {}

std::shared_ptr<OccupancyGrid::Tile> OccupancyGrid::NewTile(const Tile& cells) const {
  if (pool_ == nullptr) return std::make_shared<Tile>(cells);
  return std::allocate_shared<Tile>(TilePoolAllocator<Tile>(pool_), cells);
}

OccupancyGrid::Tile& OccupancyGrid::MutableTile(TileIndex t) {
  std::shared_ptr<Tile>& slot = tiles_[TileSlot(t)];
  if (slot == nullptr) {
    static constexpr Tile kUnknown{};  // all cells L = 0
    slot = NewTile(kUnknown);
  } else if (slot.use_count() > 1) {
    // Shared with a copy of this grid: clone before the first write (copy-on-write).
    slot = NewTile(*slot);
  } else {
    // Sole owner, maybe because another grid on another thread of a ParallelFor just
    // dropped its reference (shared_ptr's decrement releases): see its writes first.
    std::atomic_thread_fence(std::memory_order_acquire);
  }
  return *slot;
}

void OccupancyGrid::SetLogOdds(CellIndex c, double value) {
  NXTMAP_CHECK(geometry_.Contains(c), "cell outside the grid");
  MutableTile(TileOf(c))[LocalIndex(c)] =
      static_cast<Cell>(std::clamp(value, -kLogOddsBound, kLogOddsBound));
}

std::size_t OccupancyGrid::TouchedTileCount() const {
  return static_cast<std::size_t>(
      std::count_if(tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr; }));
}

std::size_t OccupancyGrid::SharedTileCount() const {
  return static_cast<std::size_t>(std::count_if(
      tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr && t.use_count() > 1; }));
}

}  // namespace nxtmap
