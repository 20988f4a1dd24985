#include "server/explore/nearest_route.h"

#include <gtest/gtest.h>

#include "server/explore/testing/node_grid.h"

#include "common/angle.h"
#include "server/explore/route_planner.h"

namespace nxtmap {
namespace {

using testing::NodeGrid;

RouteRequest Unexplored(const SearchNodes& nodes, NodeId from, double heading, double turn_cost) {
  RouteRequest r;
  r.from = from;
  r.heading_rad = heading;
  r.turn_cost_m_per_rad = turn_cost;
  for (const SearchNode& n : nodes.nodes()) {
    r.target.push_back(!n.explored);
    r.passable.push_back(true);
  }
  return r;
}

TEST(NearestRouteTest, TurningDecidesBetweenEquallyNearTargets) {
  SearchNodes nodes{NodeGrid(3, 3)};
  const NodeId c = nodes.CentreNode();
  nodes.MarkExplored(c);
  // Facing west, the west node costs no turn; the seed's BFS takes east (listed first).
  const std::vector<NodeId> route = PlanNearestRoute(nodes, Unexplored(nodes, c, kPi, 0.1));
  EXPECT_EQ(route, std::vector<NodeId>{*nodes.Find(-1, 0)});
  EXPECT_EQ(PlanRoute(nodes, c), std::vector<NodeId>{*nodes.Find(1, 0)});
  // Without a turning cost the tie goes east, north, west, south, as the seed's.
  EXPECT_EQ(PlanNearestRoute(nodes, Unexplored(nodes, c, kPi, 0.0)),
            std::vector<NodeId>{*nodes.Find(1, 0)});
}

TEST(NearestRouteTest, MatchesTheSeedsHopCountWithoutTurningCost) {
  SearchNodes nodes{NodeGrid(7, 5)};
  for (NodeId id = 0; id < nodes.size(); ++id) {
    if (id % 5 != 0) nodes.MarkExplored(id);
  }
  nodes.RemoveConnection(*nodes.Find(0, 0), *nodes.Find(1, 0));
  nodes.RemoveConnection(*nodes.Find(0, 1), *nodes.Find(1, 1));
  for (NodeId from = 0; from < nodes.size(); ++from) {
    const std::vector<NodeId> seed = PlanRoute(nodes, from);
    const std::vector<NodeId> nearest = PlanNearestRoute(nodes, Unexplored(nodes, from, 0.0, 0.0));
    EXPECT_EQ(seed.size(), nearest.size()) << "from " << from;
    if (!nearest.empty()) {
      EXPECT_FALSE(nodes.IsExplored(nearest.back()));
    }
  }
}

TEST(NearestRouteTest, KeepsToPassableNodesAndConnections) {
  SearchNodes nodes{NodeGrid(5, 1)};  // a corridor, columns -2..2
  const NodeId from = *nodes.Find(-2, 0);
  RouteRequest r = Unexplored(nodes, from, 0.0, 0.1);
  for (std::size_t i = 0; i < r.target.size(); ++i) r.target[i] = false;
  r.target[static_cast<std::size_t>(*nodes.Find(2, 0))] = true;
  EXPECT_EQ(PlanNearestRoute(nodes, r).size(), 4u);
  r.passable[static_cast<std::size_t>(*nodes.Find(0, 0))] = false;
  EXPECT_TRUE(PlanNearestRoute(nodes, r).empty());
  const std::vector<bool> reached = ReachableNodes(nodes, from, r.passable);
  EXPECT_TRUE(reached[static_cast<std::size_t>(*nodes.Find(0, 0))]);  // reached, not passed
  EXPECT_FALSE(reached[static_cast<std::size_t>(*nodes.Find(1, 0))]);
  r.passable.assign(r.passable.size(), true);
  ASSERT_TRUE(nodes.RemoveConnection(*nodes.Find(0, 0), *nodes.Find(1, 0)));
  EXPECT_TRUE(PlanNearestRoute(nodes, r).empty());
}

TEST(NearestRouteTest, PrefersAStraightDetourToAZigzagOfEqualLength) {
  // From the south-west corner of a 3 x 3 grid facing east to the north-east corner: along
  // the bottom and up the right side (one turn) beats a staircase (three turns).
  SearchNodes nodes{NodeGrid(3, 3)};
  const NodeId sw = *nodes.Find(-1, -1);
  RouteRequest r = Unexplored(nodes, sw, 0.0, 0.1);
  r.target.assign(r.target.size(), false);
  r.target[static_cast<std::size_t>(*nodes.Find(1, 1))] = true;
  const std::vector<NodeId> expected{*nodes.Find(0, -1), *nodes.Find(1, -1), *nodes.Find(1, 0),
                                     *nodes.Find(1, 1)};
  EXPECT_EQ(PlanNearestRoute(nodes, r), expected);
}

}  // namespace
}  // namespace nxtmap
