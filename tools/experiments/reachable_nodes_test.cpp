#include "tools/experiments/reachable_nodes.h"

#include <gtest/gtest.h>

#include "common/world/arenas.h"

namespace nxtmap::experiments {
namespace {

std::vector<Vec2> Grid3x3(Vec2 centre, double spacing) {
  std::vector<Vec2> out;
  for (int row = -1; row <= 1; ++row) {
    for (int col = -1; col <= 1; ++col) out.push_back({centre.x + col * spacing, centre.y + row * spacing});
  }
  return out;
}

TEST(ReachableNodesTest, AnEmptyRoomReachesEveryNode) {
  world::World w;
  w.start = MakePose(0.8, 0.8, 0.0);
  const std::vector<bool> r = ReachableNodes(w, Grid3x3({0.8, 0.8}, 0.3), 0.3, 0.08);
  for (bool b : r) EXPECT_TRUE(b);
}

TEST(ReachableNodesTest, ANodeInsideABoxOrBehindAWallIsNot) {
  world::World w;
  w.start = MakePose(0.8, 0.8, 0.0);
  // A box over the north-east node (1.1, 1.1).
  w.obstacles.push_back({world::Box{{1.05, 1.05}, 0.1, 0.1}});
  // A thin wall between the centre and the east node, and round it: the east node (1.1, 0.8)
  // is reached the long way, through the south-east one.
  w.obstacles.push_back({world::Segment{{0.95, 0.7}, {0.95, 0.9}}});
  const std::vector<Vec2> nodes = Grid3x3({0.8, 0.8}, 0.3);
  const std::vector<bool> r = ReachableNodes(w, nodes, 0.3, 0.08);
  EXPECT_FALSE(r[8]);  // north-east, inside the box
  EXPECT_TRUE(r[5]);   // east, round the wall
  EXPECT_TRUE(r[4]);
  int count = 0;
  for (bool b : r) count += b ? 1 : 0;
  EXPECT_EQ(count, 8);
}

TEST(ReachableNodesTest, TheDefaultArenaLosesTheNodesItsBoxesReach) {
  const Result<world::World> w = world::BuiltInArena("default");
  ASSERT_TRUE(w.ok());
  const std::vector<bool> r = ReachableNodes(*w, Grid3x3({0.8, 0.8}, 0.3), 0.3, 0.08);
  int count = 0;
  for (bool b : r) count += b ? 1 : 0;
  EXPECT_LT(count, 9);  // the upper-left box reaches into the explored area's corner
  EXPECT_TRUE(r[4]);
}

}  // namespace
}  // namespace nxtmap::experiments
