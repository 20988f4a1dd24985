#include "server/mapping/tile_pool.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include "server/mapping/occupancy_grid.h"
#include "server/mapping/parallel_for.h"

namespace nxtmap {
namespace {

const GridGeometry kGeometry(Vec2{0.0, 0.0}, 0.02, 100, 100);  // 4 x 4 tiles

// One cell in each of three tiles.
void WriteThreeTiles(OccupancyGrid& grid, double value) {
  grid.SetLogOdds({1, 1}, value);
  grid.SetLogOdds({40, 1}, value);
  grid.SetLogOdds({70, 70}, value);
}

TEST(TilePoolTest, ClonesReuseTheBlocksOfDroppedCopies) {
  auto pool = std::make_shared<TilePool>();
  OccupancyGrid grid(kGeometry, pool);
  WriteThreeTiles(grid, 1.0);
  EXPECT_EQ(pool->FreeBlockCount(), 0u);
  {
    OccupancyGrid copy = grid;
    WriteThreeTiles(copy, 2.0);  // three clones
    EXPECT_EQ(copy.SharedTileCount(), 0u);
  }
  EXPECT_EQ(pool->FreeBlockCount(), 3u);  // the copy's clones, back in the pool
  OccupancyGrid again = grid;
  WriteThreeTiles(again, 3.0);
  EXPECT_EQ(pool->FreeBlockCount(), 0u);  // reused, not allocated
  // Copy-on-write stays invisible: each grid has its own values.
  EXPECT_EQ(grid.LogOdds({40, 1}), 1.0);
  EXPECT_EQ(again.LogOdds({40, 1}), 3.0);
  EXPECT_EQ(again.LogOdds({2, 2}), 0.0);
}

TEST(TilePoolTest, TilesOutliveTheirPoolsOwner) {
  std::optional<OccupancyGrid> survivor;
  {
    OccupancyGrid grid(kGeometry, std::make_shared<TilePool>());
    WriteThreeTiles(grid, -4.0);
    survivor = grid;  // e.g. a snapshot's copy, kept after the particle set is gone
  }
  EXPECT_EQ(survivor->LogOdds({70, 70}), -4.0);
  survivor->SetLogOdds({70, 70}, 5.0);  // its own tile now, from the same pool
  EXPECT_EQ(survivor->LogOdds({70, 70}), 5.0);
}

// Copies sharing tiles, written and dropped on two threads: every grid ends with exactly
// its own writes (the pool hands each block to one tile at a time).
TEST(TilePoolTest, ParallelClonesAndReleasesStayApart) {
  auto pool = std::make_shared<TilePool>();
  OccupancyGrid base(kGeometry, pool);
  WriteThreeTiles(base, 0.5);
  for (int round = 0; round < 20; ++round) {
    std::vector<OccupancyGrid> grids(64, base);
    ParallelFor(grids.size(), 2, [&](std::size_t i) {
      const double v = static_cast<double>(i % 17) - 8.0;
      WriteThreeTiles(grids[i], v);
      grids[i].SetLogOdds({99, 99}, v);
    });
    for (std::size_t i = 0; i < grids.size(); ++i) {
      const double v = static_cast<double>(i % 17) - 8.0;
      ASSERT_EQ(grids[i].LogOdds({40, 1}), v) << i;
      ASSERT_EQ(grids[i].LogOdds({99, 99}), v) << i;
    }
  }
  EXPECT_EQ(base.LogOdds({1, 1}), 0.5);
  EXPECT_GE(pool->FreeBlockCount(), 4u * 64u);  // every round's clones came back
}

}  // namespace
}  // namespace nxtmap
