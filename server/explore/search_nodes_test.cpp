#include "server/explore/search_nodes.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

TEST(SearchNodesTest, SeedDefaultsGiveThreeByThreeAroundTheCentre) {
  const SearchNodes nodes{ExploreOptions{}};
  // 1.6 m area, 0.5 m border: a 0.6 m region; 0.3 m spacing puts nodes at -0.3, 0, 0.3.
  ASSERT_EQ(nodes.size(), 9);
  EXPECT_EQ(nodes.half_cols(), 1);
  EXPECT_EQ(nodes.half_rows(), 1);
  const SearchNode& centre = nodes.node(nodes.CentreNode());
  EXPECT_EQ(centre.col, 0);
  EXPECT_EQ(centre.row, 0);
  EXPECT_EQ(centre.position, (Vec2{0.0, 0.0}));
  const SearchNode& sw = nodes.node(*nodes.Find(-1, -1));
  EXPECT_DOUBLE_EQ(sw.position.x, -0.3);
  EXPECT_DOUBLE_EQ(sw.position.y, -0.3);
  const SearchNode& ne = nodes.node(*nodes.Find(1, 1));
  EXPECT_DOUBLE_EQ(ne.position.x, 0.3);
  EXPECT_DOUBLE_EQ(ne.position.y, 0.3);
  for (const SearchNode& n : nodes.nodes()) EXPECT_FALSE(n.explored);
}

TEST(SearchNodesTest, PlacementStartsAtTheCentreAndKeepsTheBorder) {
  ExploreOptions o;
  o.area.centre = {2.0, -1.0};
  o.area.width_m = 3.0;   // region 3.0 - 2 * 0.4 = 2.2 m wide: 1.1 m half-width
  o.area.height_m = 1.4;  // region 0.6 m high: 0.3 m half-height
  o.border_m = 0.4;
  o.spacing_m = 0.25;
  const SearchNodes nodes{o};
  EXPECT_EQ(nodes.half_cols(), 4);  // 4 * 0.25 = 1.0 <= 1.1 < 1.25
  EXPECT_EQ(nodes.half_rows(), 1);  // 0.25 <= 0.3 < 0.5
  ASSERT_EQ(nodes.size(), 9 * 3);
  EXPECT_EQ(nodes.node(nodes.CentreNode()).position, (Vec2{2.0, -1.0}));
  for (const SearchNode& n : nodes.nodes()) {
    EXPECT_DOUBLE_EQ(n.position.x, 2.0 + 0.25 * n.col);
    EXPECT_DOUBLE_EQ(n.position.y, -1.0 + 0.25 * n.row);
    EXPECT_GE(n.position.x - o.area.MinX(), o.border_m - 1e-12);
    EXPECT_GE(o.area.MaxX() - n.position.x, o.border_m - 1e-12);
    EXPECT_GE(n.position.y - o.area.MinY(), o.border_m - 1e-12);
    EXPECT_GE(o.area.MaxY() - n.position.y, o.border_m - 1e-12);
  }
  EXPECT_FALSE(nodes.Find(5, 0).has_value());
  EXPECT_FALSE(nodes.Find(0, -2).has_value());
}

TEST(SearchNodesTest, RegionNarrowerThanOneSpacingHoldsOnlyTheCentre) {
  ExploreOptions o;
  o.area.width_m = 1.0;
  o.area.height_m = 1.0;
  o.border_m = 0.5;  // a region of zero size is allowed: the start node alone
  const SearchNodes nodes{o};
  ASSERT_EQ(nodes.size(), 1);
  EXPECT_TRUE(nodes.ConnectedNodes(nodes.CentreNode()).empty());
}

TEST(SearchNodesTest, StartsFourConnected) {
  const SearchNodes nodes{ExploreOptions{}};
  const NodeId c = nodes.CentreNode();
  // East, north, west, south.
  const std::vector<NodeId> expected{*nodes.Find(1, 0), *nodes.Find(0, 1), *nodes.Find(-1, 0),
                                     *nodes.Find(0, -1)};
  EXPECT_EQ(nodes.ConnectedNodes(c), expected);
  EXPECT_EQ(nodes.ConnectedNodes(*nodes.Find(-1, -1)).size(), 2u);  // a corner
  EXPECT_EQ(nodes.ConnectedNodes(*nodes.Find(0, -1)).size(), 3u);   // an edge
  EXPECT_FALSE(nodes.Connected(c, *nodes.Find(1, 1)));              // no diagonals
  EXPECT_EQ(nodes.Connections().size(), 12u);  // 3 rows x 2 + 3 columns x 2
}

TEST(SearchNodesTest, RemovingAConnectionRemovesBothDirectionsOnce) {
  SearchNodes nodes{ExploreOptions{}};
  const NodeId c = nodes.CentreNode();
  const NodeId e = *nodes.Find(1, 0);
  EXPECT_TRUE(nodes.RemoveConnection(e, c));
  EXPECT_FALSE(nodes.Connected(c, e));
  EXPECT_FALSE(nodes.Connected(e, c));
  EXPECT_FALSE(nodes.RemoveConnection(c, e));
  EXPECT_FALSE(nodes.RemoveConnection(c, *nodes.Find(1, 1)));  // never neighbours
  EXPECT_EQ(nodes.ConnectedNodes(c).size(), 3u);
  EXPECT_EQ(nodes.Connections().size(), 11u);
}

TEST(SearchNodesTest, ARemovedConnectionCanBeRestoredOnlyBetweenNeighbours) {
  SearchNodes nodes{ExploreOptions{}};
  const NodeId c = nodes.CentreNode();
  const NodeId e = *nodes.Find(1, 0);
  EXPECT_FALSE(nodes.RestoreConnection(c, e));  // connected already
  ASSERT_TRUE(nodes.RemoveConnection(c, e));
  EXPECT_TRUE(nodes.RestoreConnection(e, c));
  EXPECT_TRUE(nodes.Connected(c, e));
  EXPECT_TRUE(nodes.Connected(e, c));
  EXPECT_FALSE(nodes.RestoreConnection(c, *nodes.Find(1, 1)));  // a diagonal
  EXPECT_EQ(nodes.Connections().size(), 12u);
}

TEST(SearchNodesTest, ExploredFlags) {
  SearchNodes nodes{ExploreOptions{}};
  EXPECT_EQ(nodes.ExploredCount(), 0);
  nodes.MarkExplored(nodes.CentreNode());
  nodes.MarkExplored(nodes.CentreNode());
  EXPECT_TRUE(nodes.IsExplored(nodes.CentreNode()));
  EXPECT_FALSE(nodes.IsExplored(*nodes.Find(1, 0)));
  EXPECT_EQ(nodes.ExploredCount(), 1);
}

TEST(ExploreOptionsTest, ValidationNamesTheProblem) {
  EXPECT_TRUE(ValidateExploreOptions(ExploreOptions{}).ok());
  ExploreOptions o;
  o.spacing_m = 0.0;
  EXPECT_EQ(ValidateExploreOptions(o).error().message, "spacing_m must be > 0");
  o = {};
  o.border_m = 0.9;
  EXPECT_NE(ValidateExploreOptions(o).error().message.find("border_m"), std::string::npos);
  o = {};
  o.area.width_m = -1.0;
  EXPECT_NE(ValidateExploreOptions(o).error().message.find("width"), std::string::npos);
}

}  // namespace
}  // namespace nxtmap
