#include "server/session/occupied_near.h"

#include <gtest/gtest.h>

#include "server/session/testing/map_fixtures.h"

namespace nxtmap {
namespace {

OccupancyGrid FreeMap() {
  OccupancyGrid map(GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 2.0, 2.0}));
  testing::PaintDisc(map, {0.0, 0.0}, 1.0, -3.0);
  return map;
}

TEST(OccupiedNearTest, AnObstacleCountsWithinTheRadiusOfTheSegmentOnly) {
  OccupancyGrid map = FreeMap();
  const Vec2 a{-0.4, 0.0}, b{0.4, 0.0};
  EXPECT_FALSE(OccupiedNear(map, a, b, 0.06));
  testing::PaintDisc(map, {0.0, 0.1}, 0.02, 3.0);  // 0.1 m beside the link's middle
  EXPECT_FALSE(OccupiedNear(map, a, b, 0.06));
  EXPECT_TRUE(OccupiedNear(map, a, b, 0.12));
  // Beyond an end the distance is to the end, not to the line through it.
  testing::PaintDisc(map, {0.0, 0.1}, 0.02, -3.0);
  testing::PaintDisc(map, {0.5, 0.0}, 0.02, 3.0);
  EXPECT_FALSE(OccupiedNear(map, a, b, 0.06));
  EXPECT_TRUE(OccupiedNear(map, a, b, 0.12));
  // A point: a == b.
  EXPECT_TRUE(OccupiedNear(map, {0.45, 0.0}, {0.45, 0.0}, 0.06));
  EXPECT_FALSE(OccupiedNear(map, {0.3, 0.0}, {0.3, 0.0}, 0.06));
}

TEST(OccupiedNearTest, UnknownAndFreeCellsAndCellsOffTheGridAreNotObstacles) {
  OccupancyGrid map(GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 2.0, 2.0}));
  testing::PaintDisc(map, {0.0, 0.0}, 0.2, 0.5);  // leaning occupied, below the threshold
  EXPECT_FALSE(OccupiedNear(map, {-0.1, 0.0}, {0.1, 0.0}, 0.06));
  EXPECT_FALSE(OccupiedNear(map, {0.9, 0.9}, {1.5, 1.5}, 0.3));  // half off the grid
}

}  // namespace
}  // namespace nxtmap
