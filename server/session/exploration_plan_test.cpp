#include "server/session/exploration_plan.h"

#include <gtest/gtest.h>

#include "server/explore/route_planner.h"
#include "server/session/testing/map_fixtures.h"

namespace nxtmap {
namespace {

struct World {
  ExploreOptions explore = SeedExploration(ExploreOptions{});
  SearchNodes nodes{explore};
  OccupancyGrid map{GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 1.6, 1.6})};
  SonarOptions sonar;
  SweepSpec sweep;
  PlanInputs In(NodeId current) const {
    return PlanInputs{nodes, map, current, 0.0, explore, sonar, sweep};
  }
  void Set(Vec2 p, double radius_m, double log_odds) { testing::PaintDisc(map, p, radius_m, log_odds); }
};

TEST(ExplorationPlanTest, TheSeedOptionsGiveTheSeedsRoute) {
  World w;
  const NodeId c = w.nodes.CentreNode();
  w.nodes.MarkExplored(c);
  EXPECT_EQ(NextRoute(w.In(c)), PlanRoute(w.nodes, c));
}

TEST(ExplorationPlanTest, NodesTheMapShowsOccupiedAreNotTargets) {
  World w;
  w.explore.route_order = RouteOrder::kNearest;
  const NodeId c = w.nodes.CentreNode();
  w.nodes.MarkExplored(c);
  const NodeId east = *w.nodes.Find(1, 0);
  w.Set(w.nodes.node(east).position, 0.03, 3.0);
  EXPECT_EQ(GroundAtNodes(w.nodes, w.map, 0.04)[static_cast<std::size_t>(east)], NodeGround::kOccupied);
  const std::vector<NodeId> route = NextRoute(w.In(c));
  ASSERT_FALSE(route.empty());
  EXPECT_NE(route.back(), east);
  // Everything else explored: the east node is left, inside an obstacle on the map.
  for (NodeId id = 0; id < w.nodes.size(); ++id) {
    if (id != east) w.nodes.MarkExplored(id);
  }
  EXPECT_TRUE(NextRoute(w.In(c)).empty());
  const UnexploredCounts left = CountUnexplored(w.In(c));
  EXPECT_EQ(left.Count(NodeLeft::kInsideObstacle), 1);
  EXPECT_EQ(left.Unreachable(), 1);
}

TEST(ExplorationPlanTest, UnexploredNodesAreCountedByWhyTheyWereLeft) {
  World w;  // the seed's options
  const NodeId c = w.nodes.CentreNode();
  const NodeId ne = *w.nodes.Find(1, 1);
  const NodeId sw = *w.nodes.Find(-1, -1);
  for (NodeId id = 0; id < w.nodes.size(); ++id) {
    if (id != ne && id != sw) w.nodes.MarkExplored(id);
  }
  // The north-east corner lost both its links; the south-west one lost one, and its other
  // neighbour is cut off from the centre.
  w.nodes.RemoveConnection(ne, *w.nodes.Find(0, 1));
  w.nodes.RemoveConnection(ne, *w.nodes.Find(1, 0));
  w.nodes.RemoveConnection(sw, *w.nodes.Find(-1, 0));
  const NodeId s = *w.nodes.Find(0, -1);
  w.nodes.RemoveConnection(s, c);
  w.nodes.RemoveConnection(s, *w.nodes.Find(1, -1));
  w.nodes.RemoveConnection(sw, s);
  EXPECT_TRUE(NextRoute(w.In(c)).empty());
  const UnexploredCounts left = CountUnexplored(w.In(c));
  EXPECT_EQ(left.Count(NodeLeft::kEveryLinkBlocked), 2);
  EXPECT_EQ(left.Count(NodeLeft::kCutOff), 0);
  // Each node's own state, for metrics.json's nodes[].left.
  ASSERT_EQ(left.per_node.size(), static_cast<std::size_t>(w.nodes.size()));
  EXPECT_EQ(left.per_node[static_cast<std::size_t>(ne)], NodeLeft::kEveryLinkBlocked);
  EXPECT_EQ(left.per_node[static_cast<std::size_t>(sw)], NodeLeft::kEveryLinkBlocked);
  EXPECT_EQ(left.per_node[static_cast<std::size_t>(c)], NodeLeft::kExplored);
  EXPECT_STREQ(ToString(NodeLeft::kKnownUnvisited), "known_unvisited");
}

TEST(ExplorationPlanTest, AFrontierTargetIsKnownFreeAndStillWorthASweep) {
  World w;
  w.explore.strategy = ExploreStrategy::kFrontier;
  w.explore.route_order = RouteOrder::kNearest;
  const NodeId c = w.nodes.CentreNode();
  w.nodes.MarkExplored(c);
  // Known free around the centre out to 0.35 m: the four neighbours are free and see
  // unknown space beyond; the corners (0.42 m away) are not known yet.
  w.Set({0.0, 0.0}, 0.35, -2.0);
  const std::vector<NodeId> route = NextRoute(w.In(c));
  ASSERT_EQ(route.size(), 1u);
  EXPECT_EQ(route[0], *w.nodes.Find(1, 0));  // facing east: no turn
  // Known free everywhere: nothing is worth a sweep, the exploration is done.
  w.Set({0.0, 0.0}, 2.0, -2.0);
  EXPECT_TRUE(NextRoute(w.In(c)).empty());
  EXPECT_EQ(CountUnexplored(w.In(c)).Count(NodeLeft::kKnownUnvisited), 8);
}

TEST(ExplorationPlanTest, AFrontierNodeNotSeenFreeIsATargetBesideANodeVisited) {
  World w;
  w.explore.strategy = ExploreStrategy::kFrontier;
  w.explore.route_order = RouteOrder::kNearest;
  const NodeId c = w.nodes.CentreNode();
  const NodeId east = *w.nodes.Find(1, 0);
  // Known free around the centre and the east node only; everything else explored but the
  // north-east corner, which the map has not shown free (unknown ground, unknown beyond).
  w.Set({0.0, 0.0}, 0.1, -2.0);
  w.Set(w.nodes.node(east).position, 0.1, -2.0);
  const NodeId ne = *w.nodes.Find(1, 1);
  for (NodeId id = 0; id < w.nodes.size(); ++id) {
    if (id != ne && id != east) w.nodes.MarkExplored(id);
  }
  // Beside explored nodes (north, the centre row): a target, though never seen free.
  EXPECT_EQ(NextRoute(w.In(c)).back(), east);  // nearer, and free
  w.nodes.MarkExplored(east);
  const std::vector<NodeId> route = NextRoute(w.In(c));
  ASSERT_FALSE(route.empty());
  EXPECT_EQ(route.back(), ne);
  // Shown occupied, it is not.
  w.Set(w.nodes.node(ne).position, 0.03, 3.0);
  EXPECT_TRUE(NextRoute(w.In(c)).empty());
  EXPECT_EQ(CountUnexplored(w.In(c)).Count(NodeLeft::kInsideObstacle), 1);
}

}  // namespace
}  // namespace nxtmap
