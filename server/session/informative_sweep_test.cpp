#include "server/session/informative_sweep.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "server/session/testing/map_fixtures.h"

namespace nxtmap {
namespace {

GridGeometry Geometry() { return GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 2.0, 2.0}); }

using testing::PaintDisc;

TEST(InformativeSweepTest, AnUnknownMapIsWorthAFullSweepAndAConeIsAboutItsArea) {
  const OccupancyGrid g(Geometry());
  const SonarOptions sonar;
  const std::vector<double> gains = ReadingGains(g, MakePose(0, 0, 0), SweepSpec{}, sonar);
  ASSERT_EQ(gains.size(), 23u);
  const double cone_m2 = sonar.range_m * sonar.range_m * sonar.half_angle_rad;  // 0.087
  for (double a : gains) EXPECT_NEAR(a, cone_m2, 0.1 * cone_m2);
  EXPECT_EQ(InformativeSweep(g, MakePose(0, 0, 0), SweepSpec{}, sonar, 0.01), SweepSpec{});
}

TEST(InformativeSweepTest, AKnownNeighbourhoodIsSkipped) {
  OccupancyGrid g(Geometry());
  PaintDisc(g, {0.0, 0.0}, 0.6, -2.0);  // known free out past the range
  const SweepSpec s = InformativeSweep(g, MakePose(0, 0, 0), SweepSpec{}, SonarOptions{}, 0.01);
  EXPECT_EQ(s.count, 0);
}

TEST(InformativeSweepTest, OnlyTheUnknownSideIsSwept) {
  OccupancyGrid g(Geometry());
  PaintDisc(g, {0.0, 0.0}, 0.6, -2.0);
  // Unknown again to the robot's left (+y, around 90 degrees): a counter-clockwise sweep
  // reaches it within a few readings and stops there.
  PaintDisc(g, {0.0, 0.45}, 0.12, 0.0);
  const SweepSpec ccw = InformativeSweep(g, MakePose(0, 0, 0), SweepSpec{}, SonarOptions{}, 0.005);
  EXPECT_GT(ccw.count, 0);
  EXPECT_LE(ccw.count, 9);  // reading 6 faces 90 degrees; the cone reaches 20 degrees on
  EXPECT_GT(ccw.step_rad, 0.0);
  // To the right (-y) a clockwise sweep is the short way round.
  const SweepSpec cw = InformativeSweep(g, MakePose(0, 0, kPi), SweepSpec{}, SonarOptions{}, 0.005);
  EXPECT_LE(cw.count, 9);
  EXPECT_LT(cw.step_rad, 0.0);
}

TEST(InformativeSweepTest, UnknownSpaceBehindAnOccupiedWallIsNotCounted) {
  OccupancyGrid g(Geometry());
  PaintDisc(g, {0.0, 0.0}, 0.15, -2.0);
  // A ring of occupied cells at 0.15 m to 0.19 m all round: nothing beyond is visible.
  const GridGeometry& geo = g.geometry();
  for (int y = 0; y < geo.height(); ++y) {
    for (int x = 0; x < geo.width(); ++x) {
      const Vec2 c = geo.CellCentre({x, y});
      const double r = std::hypot(c.x, c.y);
      if (r > 0.15 && r < 0.19) g.SetLogOdds({x, y}, 3.0);
    }
  }
  EXPECT_EQ(InformativeSweep(g, MakePose(0, 0, 0), SweepSpec{}, SonarOptions{}, 0.01).count, 0);
}

}  // namespace
}  // namespace nxtmap
