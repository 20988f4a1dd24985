#include "server/mapping/grid_geometry.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

// Exact binary values so corner cells are exact: origin (0, 0), 0.5 m cells, 4 x 2.
const GridGeometry kSmall(Vec2{0.0, 0.0}, 0.5, 4, 2);

TEST(GridGeometryTest, OriginIsLowerLeftCornerOfCellZero) {
  EXPECT_EQ(kSmall.WorldToCell({0.0, 0.0}), (CellIndex{0, 0}));
  EXPECT_EQ(kSmall.WorldToCell({0.4999, 0.4999}), (CellIndex{0, 0}));
  EXPECT_EQ(kSmall.WorldToCell({0.5, 0.0}), (CellIndex{1, 0}));
  EXPECT_EQ(kSmall.WorldToCell({-1e-12, 0.0}), (CellIndex{-1, 0}));
  EXPECT_FALSE(kSmall.Contains(Vec2{-1e-12, 0.0}));
  EXPECT_TRUE(kSmall.Contains(Vec2{0.0, 0.0}));
}

TEST(GridGeometryTest, CellCoordinatesAreItsCentre) {
  EXPECT_EQ(kSmall.CellCentre({0, 0}), (Vec2{0.25, 0.25}));
  EXPECT_EQ(kSmall.CellCentre({3, 1}), (Vec2{1.75, 0.75}));
  EXPECT_EQ(kSmall.WorldToCell(kSmall.CellCentre({3, 1})), (CellIndex{3, 1}));
}

TEST(GridGeometryTest, UpperCornerCellAndOutside) {
  EXPECT_EQ(kSmall.WorldToCell({1.9999, 0.9999}), (CellIndex{3, 1}));
  EXPECT_TRUE(kSmall.Contains(CellIndex{3, 1}));
  // The upper edges belong to the next cell, outside the grid.
  EXPECT_EQ(kSmall.WorldToCell({2.0, 1.0}), (CellIndex{4, 2}));
  EXPECT_FALSE(kSmall.Contains(CellIndex{4, 1}));
  EXPECT_FALSE(kSmall.Contains(CellIndex{3, 2}));
  EXPECT_FALSE(kSmall.Contains(CellIndex{-1, 0}));
}

TEST(GridGeometryTest, FlatIndexIsRowMajor) {
  EXPECT_EQ(kSmall.FlatIndex({0, 0}), 0u);
  EXPECT_EQ(kSmall.FlatIndex({3, 0}), 3u);
  EXPECT_EQ(kSmall.FlatIndex({0, 1}), 4u);
  EXPECT_EQ(kSmall.FlatIndex({3, 1}), 7u);
  EXPECT_EQ(kSmall.CellCount(), 8u);
}

TEST(GridGeometryTest, CentredSeedArena) {
  // The seed's 1.6 m x 1.6 m area at 2 cm, centred on the start node.
  const GridGeometry g = GridGeometry::Centred({0.0, 0.0}, GridOptions{});
  EXPECT_EQ(g.width(), 80);
  EXPECT_EQ(g.height(), 80);
  EXPECT_DOUBLE_EQ(g.origin().x, -0.8);
  EXPECT_DOUBLE_EQ(g.origin().y, -0.8);
  EXPECT_EQ(g.WorldToCell({0.001, 0.001}), (CellIndex{40, 40}));
  EXPECT_EQ(g.WorldToCell({-0.001, -0.001}), (CellIndex{39, 39}));
  EXPECT_EQ(g.WorldToCell({-0.799, 0.799}), (CellIndex{0, 79}));
  EXPECT_NEAR(g.CellCentre({0, 0}).x, -0.79, 1e-12);
  EXPECT_NEAR(g.CellCentre({79, 79}).y, 0.79, 1e-12);
}

TEST(GridGeometryTest, CentredRoundsUpPartialCells) {
  const GridGeometry g = GridGeometry::Centred({1.0, 2.0}, GridOptions{0.02, 0.105, 10.0});
  EXPECT_EQ(g.width(), 6);
  EXPECT_EQ(g.height(), 500);
  EXPECT_NEAR(g.origin().x, 1.0 - 0.06, 1e-12);
}

TEST(GridGeometryTest, FarAwayPointsStayOutside) {
  EXPECT_FALSE(kSmall.Contains(Vec2{1e300, -1e300}));
  EXPECT_FALSE(kSmall.Contains(Vec2{-1e12, 0.5}));
}

}  // namespace
}  // namespace nxtmap
