#include "server/session/exploration_memory.h"

#include <gtest/gtest.h>

#include "server/explore/testing/node_grid.h"
#include "server/session/testing/map_fixtures.h"

namespace nxtmap {
namespace {

using testing::NodeGrid;

OccupancyGrid Map() { return OccupancyGrid(GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 1.6, 1.6})); }

// A map that shows everything free: the nodes a retry would open count (only free ground
// makes a room worth a second try).
OccupancyGrid FreeMap() {
  OccupancyGrid map(GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 2.4, 2.4}));
  testing::PaintDisc(map, {0.0, 0.0}, 2.0, -3.0);
  return map;
}

TEST(ExplorationMemoryTest, ABlockedLinkIsTriedAgainOnlyWhenNothingElseIsLeft) {
  for (const int tries : {1, 2}) {
    ExploreOptions explore = SeedExploration(NodeGrid(3, 1));  // west, centre, east
    explore.route_order = RouteOrder::kNearest;
    explore.retry_min_nodes = 1;  // the one node behind the link is worth a retry
    SearchNodes nodes{explore};
    const OccupancyGrid map = FreeMap();
    const NodeId c = nodes.CentreNode();
    const NodeId east = *nodes.Find(1, 0);
    const NodeId west = *nodes.Find(-1, 0);
    nodes.MarkExplored(c);
    ExplorationMemory memory(nodes.size());
    ASSERT_TRUE(nodes.RemoveConnection(c, east));
    memory.NoteBlocked(c, east, tries);
    const SonarOptions sonar;
    const SweepSpec sweep;
    const PlanInputs plan{nodes, map, c, 0.0, explore, sonar, sweep};
    // The west node is still reachable: the blocked link stays set aside.
    EXPECT_EQ(memory.Route(nodes, plan).nodes, std::vector<NodeId>{west});
    EXPECT_FALSE(nodes.Connected(c, east));
    nodes.MarkExplored(west);
    // Nothing else is left: with two tries the link is restored and the east node planned.
    const std::vector<NodeId> route = memory.Route(nodes, plan).nodes;
    if (tries == 1) {
      EXPECT_TRUE(route.empty());
    } else {
      EXPECT_EQ(route, std::vector<NodeId>{east});
      // Blocked a second time, it is gone for good.
      ASSERT_TRUE(nodes.RemoveConnection(c, east));
      memory.NoteBlocked(c, east, tries);
      EXPECT_TRUE(memory.Route(nodes, plan).nodes.empty());
    }
  }
}

// Links set aside are tried again only when they open enough of the area, and then only the
// ones the new route drives.
TEST(ExplorationMemoryTest, ARetryDrivesOnlyTheLinksToARoomNotEveryLinkOrACorner) {
  ExploreOptions explore = SeedExploration(NodeGrid(7, 1));  // w3 w2 w1 c e1 e2 e3
  explore.route_order = RouteOrder::kNearest;
  explore.link_tries = 2;
  explore.retry_min_nodes = 3;
  SearchNodes nodes{explore};
  OccupancyGrid map = FreeMap();
  const NodeId c = nodes.CentreNode();
  const NodeId e1 = *nodes.Find(1, 0);
  const NodeId w1 = *nodes.Find(-1, 0);
  const NodeId w2 = *nodes.Find(-2, 0);
  nodes.MarkExplored(c);
  nodes.MarkExplored(w1);
  ExplorationMemory memory(nodes.size());
  ASSERT_TRUE(nodes.RemoveConnection(c, e1));
  memory.NoteBlocked(c, e1, explore.link_tries);
  ASSERT_TRUE(nodes.RemoveConnection(w1, w2));
  memory.NoteBlocked(w1, w2, explore.link_tries);
  const SonarOptions sonar;
  const SweepSpec sweep;
  const PlanInputs plan{nodes, map, c, 0.0, explore, sonar, sweep};
  // Five nodes lie behind the two links: the nearer is driven, the other stays set aside.
  EXPECT_EQ(memory.Route(nodes, plan).nodes, std::vector<NodeId>{e1});
  EXPECT_TRUE(nodes.Connected(c, e1));
  EXPECT_FALSE(nodes.Connected(w1, w2));

  // Only two nodes behind a link (w2, w3), fewer than retry_min_nodes: no retry.
  for (int col = 1; col <= 3; ++col) nodes.MarkExplored(*nodes.Find(col, 0));
  EXPECT_TRUE(memory.Route(nodes, plan).nodes.empty());
  EXPECT_FALSE(nodes.Connected(w1, w2));
  // With retry_min_nodes 2 it would be tried, but not while the map shows a wall across it.
  explore.retry_min_nodes = 2;
  const Vec2 between = (nodes.node(w1).position + nodes.node(w2).position) * 0.5;
  testing::PaintDisc(map, between, 0.03, 3.0);
  EXPECT_TRUE(memory.Route(nodes, plan).nodes.empty());
  EXPECT_FALSE(nodes.Connected(w1, w2));
  // Nor when what lies behind is unknown rather than free (beyond an outer wall).
  testing::PaintDisc(map, between, 0.03, -3.0);
  testing::PaintDisc(map, nodes.node(*nodes.Find(-3, 0)).position, 0.1, 0.0);
  testing::PaintDisc(map, nodes.node(w2).position, 0.1, 0.0);
  EXPECT_TRUE(memory.Route(nodes, plan).nodes.empty());
  EXPECT_FALSE(nodes.Connected(w1, w2));
  // Free again: tried.
  testing::PaintDisc(map, nodes.node(w2).position, 0.1, -3.0);
  testing::PaintDisc(map, nodes.node(*nodes.Find(-3, 0)).position, 0.1, -3.0);
  EXPECT_EQ(memory.Route(nodes, plan).nodes, (std::vector<NodeId>{w1, w2}));
  EXPECT_TRUE(nodes.Connected(w1, w2));
}

// A doorway the robot came through and then found blocked link_tries times (its pose had
// drifted) is a known route: rescued after a relocalising sweep, link_tries times at most.
TEST(ExplorationMemoryTest, ALinkOnceDrivenIsRescuedAfterARelocalisingSweep) {
  struct Case {
    int link_tries;
    bool driven;
    int rescues;  // how often the link is planned again after it is gone for good
  };
  for (const Case k : {Case{2, true, 2}, Case{3, true, 3}, Case{2, false, 0}, Case{1, true, 0}}) {
    SCOPED_TRACE(::testing::Message() << "link_tries " << k.link_tries << " driven " << k.driven);
    ExploreOptions explore = SeedExploration(NodeGrid(7, 1));  // w3 w2 w1 c e1 e2 e3
    explore.route_order = RouteOrder::kNearest;
    explore.link_tries = k.link_tries;
    explore.retry_min_nodes = 3;  // e1, e2 and e3 lie behind the link
    SearchNodes nodes{explore};
    const OccupancyGrid map = FreeMap();
    const NodeId c = nodes.CentreNode();
    const NodeId e1 = *nodes.Find(1, 0);
    for (int col = -3; col <= 0; ++col) nodes.MarkExplored(*nodes.Find(col, 0));
    ExplorationMemory memory(nodes.size());
    if (k.driven) memory.NoteDriven(e1, c);  // the robot came in from e1
    const SonarOptions sonar;
    const SweepSpec sweep;
    const PlanInputs plan{nodes, map, c, 0.0, explore, sonar, sweep};
    auto block = [&] {
      ASSERT_TRUE(nodes.RemoveConnection(c, e1));
      memory.NoteBlocked(c, e1, explore.link_tries);
    };
    // Blocked link_tries times: the retries while it is set aside need no sweep first.
    for (int i = 1; i < k.link_tries; ++i) {
      block();
      const PlannedRoute retry = memory.Route(nodes, plan);
      EXPECT_EQ(retry.nodes, std::vector<NodeId>{e1});
      EXPECT_FALSE(retry.relocalise_first);
    }
    block();
    for (int i = 0; i < k.rescues; ++i) {
      const PlannedRoute rescue = memory.Route(nodes, plan);
      EXPECT_EQ(rescue.nodes, std::vector<NodeId>{e1});
      EXPECT_TRUE(nodes.Connected(c, e1));
      EXPECT_TRUE(rescue.relocalise_first);
      block();
    }
    const PlannedRoute none = memory.Route(nodes, plan);
    EXPECT_TRUE(none.nodes.empty());
    EXPECT_FALSE(nodes.Connected(c, e1));
    EXPECT_FALSE(none.relocalise_first);
  }
}

TEST(ExplorationMemoryTest, ANodeIsSweptAgainOnlyWhenTheMapThereLostWhatItsSweepGave) {
  ExploreOptions explore = NodeGrid(3, 3);
  explore.sweeps = SweepPolicy::kInformative;
  const SearchNodes nodes{explore};
  const NodeId c = nodes.CentreNode();
  const SonarOptions sonar;
  const SweepSpec full;
  ExplorationMemory memory(nodes.size());
  OccupancyGrid map = Map();
  testing::PaintDisc(map, {0.0, 0.0}, 0.3, -2.0);  // known free near the node, unknown beyond
  EXPECT_GT(memory.SweepAt(c, nodes, map, MakePose(0, 0, 0), full, sonar, explore).count, 0);
  memory.NoteSwept(c, nodes, map, full, sonar, explore);
  EXPECT_TRUE(memory.Swept(c));
  // The same map: no second sweep, though readings would still see unknown space.
  EXPECT_EQ(memory.SweepAt(c, nodes, map, MakePose(0, 0, 0), full, sonar, explore).count, 0);
  // Another best map that knows less around the node: swept again.
  const OccupancyGrid other = Map();
  EXPECT_GT(memory.SweepAt(c, nodes, other, MakePose(0, 0, 0), full, sonar, explore).count, 0);
  // The seed's full sweeps ask nothing of the map.
  EXPECT_EQ(memory.SweepAt(c, nodes, map, MakePose(0, 0, 0), full, sonar, SeedExploration(explore)), full);
}

}  // namespace
}  // namespace nxtmap
