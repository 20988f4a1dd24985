#include "server/mapping/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nxtmap {
namespace {

GridGeometry Arena() { return GridGeometry::Centred({0.0, 0.0}, GridOptions{}); }

TEST(OccupancyGridTest, StartsUnknown) {
  const OccupancyGrid grid(Arena());
  EXPECT_EQ(grid.TouchedTileCount(), 0u);
  EXPECT_EQ(grid.LogOdds({0, 0}), 0.0);
  EXPECT_EQ(grid.Probability({79, 79}), 0.5);
  EXPECT_EQ(grid.tiles_x(), 3);  // 80 cells in 32-cell tiles
}

TEST(OccupancyGridTest, ProbabilityFromLogOdds) {
  EXPECT_DOUBLE_EQ(LogOddsToProbability(0.0), 0.5);
  EXPECT_NEAR(LogOddsToProbability(std::log(3.0)), 0.75, 1e-15);
  EXPECT_NEAR(LogOddsToProbability(-std::log(3.0)), 0.25, 1e-15);
  EXPECT_NEAR(ProbabilityToLogOdds(0.75), std::log(3.0), 1e-15);
  EXPECT_NEAR(LogOddsToProbability(ProbabilityToLogOdds(0.98)), 0.98, 1e-15);
}

TEST(OccupancyGridTest, LogOddsAreBounded) {
  OccupancyGrid grid(Arena());
  grid.AddLogOdds({5, 5}, 15.0);
  grid.AddLogOdds({5, 5}, 15.0);
  EXPECT_EQ(grid.LogOdds({5, 5}), kLogOddsBound);
  grid.SetLogOdds({6, 5}, -100.0);
  EXPECT_EQ(grid.LogOdds({6, 5}), -kLogOddsBound);
  // A bounded cell can still change its mind.
  grid.AddLogOdds({5, 5}, -25.0);
  EXPECT_NEAR(grid.LogOdds({5, 5}), -5.0, 1e-6);
  EXPECT_LT(grid.Probability({5, 5}), 0.5);
}

TEST(OccupancyGridTest, WritesTouchOnlyTheirTile) {
  OccupancyGrid grid(GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 10.0, 10.0}));
  EXPECT_EQ(grid.tiles_x(), 16);  // 500 cells
  EXPECT_EQ(grid.TouchedTileCount(), 0u);
  grid.AddLogOdds({40, 40}, 1.0);
  grid.AddLogOdds({63, 33}, 1.0);  // same tile (1, 1)
  EXPECT_EQ(grid.TouchedTileCount(), 1u);
  EXPECT_NE(grid.TileAt({1, 1}), nullptr);
  EXPECT_EQ(grid.TileAt({0, 0}), nullptr);
  EXPECT_NEAR(grid.LogOdds({40, 40}), 1.0, 1e-7);
  EXPECT_EQ(grid.LogOdds({41, 40}), 0.0);
}

TEST(OccupancyGridTest, CopiesAreIndependentAfterAWrite) {
  OccupancyGrid a(Arena());
  a.SetLogOdds({10, 10}, 2.0);
  OccupancyGrid b = a;  // shares the tile
  EXPECT_EQ(a.SharedTileCount(), 1u);
  EXPECT_EQ(b.LogOdds({10, 10}), 2.0);
  b.AddLogOdds({10, 10}, 1.0);
  b.AddLogOdds({11, 10}, -1.0);
  EXPECT_EQ(a.LogOdds({10, 10}), 2.0);
  EXPECT_EQ(a.LogOdds({11, 10}), 0.0);
  EXPECT_EQ(b.LogOdds({10, 10}), 3.0);
  EXPECT_EQ(b.LogOdds({11, 10}), -1.0);
  EXPECT_EQ(a.SharedTileCount(), 0u);
  EXPECT_EQ(b.SharedTileCount(), 0u);
  // And the other way round: writing the original leaves the copy alone.
  OccupancyGrid c = a;
  a.SetLogOdds({10, 10}, -4.0);
  EXPECT_EQ(c.LogOdds({10, 10}), 2.0);
  EXPECT_EQ(a.LogOdds({10, 10}), -4.0);
}

TEST(OccupancyGridTest, ForEachTouchedCellVisitsTouchedTilesInsideTheGrid) {
  OccupancyGrid grid(Arena());  // 80 x 80: the last tile column holds 16 cells
  grid.SetLogOdds({79, 0}, 3.0);
  int visited = 0;
  double sum = 0.0;
  grid.ForEachTouchedCell([&](CellIndex c, double log_odds) {
    ++visited;
    sum += log_odds;
    EXPECT_TRUE(grid.geometry().Contains(c));
    EXPECT_GE(c.x, 64);
    EXPECT_LT(c.y, 32);
  });
  EXPECT_EQ(visited, 16 * 32);
  EXPECT_EQ(sum, 3.0);
}

TEST(OccupancyGridTest, CellsStoredAsFloat) {
  OccupancyGrid grid(Arena());
  grid.SetLogOdds({1, 2}, 1.2345678901);
  EXPECT_NEAR(grid.LogOdds({1, 2}), 1.2345678901, 1e-6);
  EXPECT_EQ(grid.LogOdds({1, 2}), static_cast<double>(1.2345678901f));
}

}  // namespace
}  // namespace nxtmap
