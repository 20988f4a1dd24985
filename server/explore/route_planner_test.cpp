#include "server/explore/route_planner.h"

#include <gtest/gtest.h>

#include "server/explore/testing/node_grid.h"

#include <deque>

namespace nxtmap {
namespace {

using testing::NodeGrid;

void ExploreAll(SearchNodes& nodes) {
  for (NodeId id = 0; id < nodes.size(); ++id) nodes.MarkExplored(id);
}

// Hop distances by a plain BFS over connections, ignoring explored flags.
std::vector<int> Hops(const SearchNodes& nodes, NodeId from) {
  std::vector<int> d(nodes.size(), -1);
  std::deque<NodeId> q{from};
  d[from] = 0;
  while (!q.empty()) {
    const NodeId n = q.front();
    q.pop_front();
    for (NodeId m : nodes.ConnectedNodes(n)) {
      if (d[m] < 0) {
        d[m] = d[n] + 1;
        q.push_back(m);
      }
    }
  }
  return d;
}

void ExpectValidRoute(const SearchNodes& nodes, NodeId from, const std::vector<NodeId>& route) {
  NodeId at = from;
  for (NodeId step : route) {
    EXPECT_TRUE(nodes.Connected(at, step)) << at << " -> " << step;
    at = step;
  }
}

TEST(RoutePlannerTest, NeighbourFirstInEastNorthWestSouthOrder) {
  SearchNodes nodes{NodeGrid(3, 3)};
  const NodeId c = nodes.CentreNode();
  nodes.MarkExplored(c);
  EXPECT_EQ(PlanRoute(nodes, c), std::vector<NodeId>{*nodes.Find(1, 0)});
  nodes.MarkExplored(*nodes.Find(1, 0));
  EXPECT_EQ(PlanRoute(nodes, c), std::vector<NodeId>{*nodes.Find(0, 1)});
}

TEST(RoutePlannerTest, RouteExcludesCurrentNodeAndEndsAtNearestUnexplored) {
  SearchNodes nodes{NodeGrid(5, 1)};  // a corridor: columns -2..2
  for (int col = -2; col <= 1; ++col) nodes.MarkExplored(*nodes.Find(col, 0));
  const std::vector<NodeId> route = PlanRoute(nodes, *nodes.Find(-2, 0));
  const std::vector<NodeId> expected{*nodes.Find(-1, 0), *nodes.Find(0, 0), *nodes.Find(1, 0),
                                     *nodes.Find(2, 0)};
  EXPECT_EQ(route, expected);
}

TEST(RoutePlannerTest, RoutesAreShortestInHops) {
  // Every node explored except a pattern of targets; from every start, the route's length
  // equals the hop distance to the nearest unexplored node.
  for (int seed = 0; seed < 7; ++seed) {
    SearchNodes nodes{NodeGrid(7, 5)};
    for (NodeId id = 0; id < nodes.size(); ++id) {
      if ((id * 7 + seed * 3) % 11 != 0) nodes.MarkExplored(id);
    }
    // Remove a few connections to make detours.
    nodes.RemoveConnection(*nodes.Find(0, 0), *nodes.Find(1, 0));
    nodes.RemoveConnection(*nodes.Find(0, 1), *nodes.Find(1, 1));
    nodes.RemoveConnection(*nodes.Find(-2, -1), *nodes.Find(-2, 0));
    for (NodeId from = 0; from < nodes.size(); ++from) {
      const std::vector<int> d = Hops(nodes, from);
      int nearest = -1;
      for (NodeId id = 0; id < nodes.size(); ++id) {
        if (id != from && !nodes.IsExplored(id) && d[id] > 0 && (nearest < 0 || d[id] < nearest)) {
          nearest = d[id];
        }
      }
      const std::vector<NodeId> route = PlanRoute(nodes, from);
      ExpectValidRoute(nodes, from, route);
      if (nearest < 0) {
        EXPECT_TRUE(route.empty());
        continue;
      }
      // The seed's BFS passes only through explored nodes, which loses nothing: every node
      // on a shortest path to the nearest unexplored node is nearer, hence explored.
      ASSERT_FALSE(route.empty()) << "from " << from;
      EXPECT_FALSE(nodes.IsExplored(route.back()));
      for (std::size_t i = 0; i + 1 < route.size(); ++i) EXPECT_TRUE(nodes.IsExplored(route[i]));
      EXPECT_EQ(static_cast<int>(route.size()), nearest) << "from " << from;
    }
  }
}

TEST(RoutePlannerTest, AvoidsRemovedConnections) {
  SearchNodes fresh{NodeGrid(3, 3)};
  const NodeId c = fresh.CentreNode();
  const NodeId east = *fresh.Find(1, 0);
  // Only the east node is left to explore, and the direct link to it is blocked: the
  // route goes round through a corner (3 hops instead of 1).
  for (NodeId id = 0; id < fresh.size(); ++id) {
    if (id != east) fresh.MarkExplored(id);
  }
  ASSERT_TRUE(fresh.RemoveConnection(c, east));
  const std::vector<NodeId> route = PlanRoute(fresh, c);
  ExpectValidRoute(fresh, c, route);
  ASSERT_EQ(route.size(), 3u);
  EXPECT_EQ(route.back(), east);
  // North before south: (0,1), (1,1), (1,0).
  const std::vector<NodeId> expected{*fresh.Find(0, 1), *fresh.Find(1, 1), east};
  EXPECT_EQ(route, expected);
}

TEST(RoutePlannerTest, EmptyWhenEveryReachableNodeIsExplored) {
  SearchNodes nodes{NodeGrid(3, 3)};
  ExploreAll(nodes);
  EXPECT_TRUE(PlanRoute(nodes, nodes.CentreNode()).empty());

  // The south-west corner is unexplored but cut off: nothing reachable remains.
  SearchNodes cut{NodeGrid(3, 3)};
  const NodeId sw = *cut.Find(-1, -1);
  for (NodeId id = 0; id < cut.size(); ++id) {
    if (id != sw) cut.MarkExplored(id);
  }
  EXPECT_FALSE(PlanRoute(cut, cut.CentreNode()).empty());
  ASSERT_TRUE(cut.RemoveConnection(sw, *cut.Find(0, -1)));
  ASSERT_TRUE(cut.RemoveConnection(sw, *cut.Find(-1, 0)));
  EXPECT_TRUE(PlanRoute(cut, cut.CentreNode()).empty());
}

TEST(RoutePlannerTest, CurrentNodeUnexploredIsNotItsOwnTarget) {
  SearchNodes nodes{NodeGrid(3, 1)};
  // Nothing explored: the nearest other node is the target, one hop away.
  EXPECT_EQ(PlanRoute(nodes, nodes.CentreNode()), std::vector<NodeId>{*nodes.Find(1, 0)});
}

TEST(RoutePlannerTest, Deterministic) {
  SearchNodes nodes{NodeGrid(9, 9)};
  for (NodeId id = 0; id < nodes.size(); id += 2) nodes.MarkExplored(id);
  const std::vector<NodeId> first = PlanRoute(nodes, nodes.CentreNode());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(PlanRoute(nodes, nodes.CentreNode()), first);
}

}  // namespace
}  // namespace nxtmap
