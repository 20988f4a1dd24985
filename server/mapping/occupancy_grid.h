#pragma once
// An occupancy grid of log-odds cells (docs/algorithms.md "Map and pose"; seed 3.1): every cell
// starts at L = 0 (P(occ) = 0.5), P(occ) = 1 - 1 / (1 + exp(L)), and L stays within
// +/- kLogOddsBound so a cell can still change its mind.
//
// Storage: fixed-size square tiles held by shared_ptr, allocated on first write and cloned
// on the first write after a copy (copy-on-write). Copying a grid copies tile pointers, so
// resampling (seed Algorithm 5) costs no cell copies, and an untouched 10 m x 10 m grid
// costs only its tile table. A null tile is unknown (all cells L = 0). Tiles come from the
// grid's TilePool when it has one (copies share it), else from the heap.

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "server/mapping/grid_geometry.h"
#include "server/mapping/tile_pool.h"

namespace nxtmap {

// Named bound on |L| (docs/algorithms.md: "for example |L| <= 20"); P(occ) stays within
// about 2e-9 of 0 and 1.
inline constexpr double kLogOddsBound = 20.0;

// P(occ) = 1 - 1 / (1 + exp(L)).
double LogOddsToProbability(double log_odds);
// The inverse, log(p / (1 - p)), for p in (0, 1).
double ProbabilityToLogOdds(double p);

class OccupancyGrid {
 public:
  static constexpr int kTileBits = 5;
  static constexpr int kTileSize = 1 << kTileBits;  // 32 x 32 cells a tile
  static constexpr int kTileCells = kTileSize * kTileSize;
  // Cells are stored as float: 4 KB a tile; all arithmetic is done in double.
  using Cell = float;
  using Tile = std::array<Cell, kTileCells>;
  // Index of a tile (tile column, tile row); cell (x, y) is in tile (x >> kTileBits,
  // y >> kTileBits) at local offset (x & (kTileSize - 1)) + (y & (kTileSize - 1)) * kTileSize.
  struct TileIndex {
    int x = 0;
    int y = 0;
  };

  explicit OccupancyGrid(const GridGeometry& geometry, std::shared_ptr<TilePool> pool = nullptr);

  const GridGeometry& geometry() const { return geometry_; }
  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }

  // Log-odds of a cell inside the grid (checked by the caller: geometry().Contains(c)).
  double LogOdds(CellIndex c) const {
    const Tile* tile = tiles_[TileSlot(c)].get();
    return tile == nullptr ? 0.0 : static_cast<double>((*tile)[LocalIndex(c)]);
  }
  double Probability(CellIndex c) const { return LogOddsToProbability(LogOdds(c)); }

  // L(c) = clamp(value, -kLogOddsBound, kLogOddsBound).
  void SetLogOdds(CellIndex c, double value);
  // L(c) = clamp(L(c) + delta, -kLogOddsBound, kLogOddsBound): the log-odds update of
  // seed Algorithm 4, line 15.
  void AddLogOdds(CellIndex c, double delta) { AddToCell(MutableTile(TileOf(c)), c, delta); }

  // Fast access for the inserter and the weighting: the tile holding cell block `t`
  // (null when untouched, i.e. unknown), and a writable tile (allocated, or cloned if
  // shared with a copy of this grid).
  const Tile* TileAt(TileIndex t) const { return tiles_[TileSlot(t)].get(); }
  Tile& MutableTile(TileIndex t);
  static TileIndex TileOf(CellIndex c) { return {c.x >> kTileBits, c.y >> kTileBits}; }
  static int LocalIndex(CellIndex c) {
    return (c.x & (kTileSize - 1)) + ((c.y & (kTileSize - 1)) << kTileBits);
  }
  static void AddToCell(Tile& tile, CellIndex c, double delta) {
    Cell& cell = tile[LocalIndex(c)];
    const double v = static_cast<double>(cell) + delta;
    cell = static_cast<Cell>(v > kLogOddsBound ? kLogOddsBound : (v < -kLogOddsBound ? -kLogOddsBound : v));
  }

  // Number of tiles ever written (shared or not); the rest are unknown.
  std::size_t TouchedTileCount() const;
  // Number of tiles this grid shares with another grid (for tests and memory reports).
  std::size_t SharedTileCount() const;

  // Calls f(CellIndex, double log_odds) for every grid cell of every touched tile, tile by
  // tile; cells of untouched tiles are unknown (L = 0) and skipped. For export.
  template <typename F>
  void ForEachTouchedCell(F&& f) const {
    for (int ty = 0; ty < tiles_y_; ++ty) {
      for (int tx = 0; tx < tiles_x_; ++tx) {
        const Tile* tile = TileAt({tx, ty});
        if (tile == nullptr) continue;
        for (int ly = 0; ly < kTileSize; ++ly) {
          const int y = (ty << kTileBits) + ly;
          if (y >= geometry_.height()) break;
          for (int lx = 0; lx < kTileSize; ++lx) {
            const int x = (tx << kTileBits) + lx;
            if (x >= geometry_.width()) break;
            f(CellIndex{x, y}, static_cast<double>((*tile)[lx + (ly << kTileBits)]));
          }
        }
      }
    }
  }

 private:
  std::shared_ptr<Tile> NewTile(const Tile& cells) const;
  std::size_t TileSlot(CellIndex c) const { return TileSlot(TileOf(c)); }
  std::size_t TileSlot(TileIndex t) const {
    return static_cast<std::size_t>(t.y) * static_cast<std::size_t>(tiles_x_) +
           static_cast<std::size_t>(t.x);
  }

  GridGeometry geometry_;
  int tiles_x_;
  int tiles_y_;
  std::vector<std::shared_ptr<Tile>> tiles_;
  std::shared_ptr<TilePool> pool_;
};

}  // namespace nxtmap
