#include "server/mapping/evidence_inserter.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "server/mapping/testing/room_sweep.h"

namespace nxtmap {
namespace {

using test_data::RoomSweep;

constexpr double kHalfSide = 0.6;

OccupancyGrid Room() {
  return OccupancyGrid(GridGeometry::Centred({0, 0}, GridOptions{0.02, 1.6, 1.6}));
}
double L(const OccupancyGrid& g, Vec2 p) { return g.LogOdds(g.geometry().WorldToCell(p)); }

TEST(EvidenceInserterTest, FreeBeforeTheWallsOccupiedOnThemNothingBeyond) {
  OccupancyGrid grid = Room();
  const Pose2 pose{0.1, -0.05, 0.2};
  const auto readings = RoomSweep(pose, pose, kHalfSide);
  const SweepEvidence evidence(readings, pose, 0.02, {});
  InsertSweepEvidence(grid, pose, evidence);
  EXPECT_LT(L(grid, {0.35, 0.0}), -0.5);   // between the robot and the east wall
  EXPECT_LT(L(grid, {-0.3, 0.2}), -0.5);
  EXPECT_GT(L(grid, {0.59, 0.0}), 0.6);    // on the east wall: occupied (P > 0.65)
  EXPECT_GT(L(grid, {0.0, -0.59}), 0.6);   // the south wall
  EXPECT_EQ(L(grid, {0.75, 0.0}), 0.0);    // behind the wall: untouched
}

TEST(EvidenceInserterTest, TheRasterTurnsAndMovesWithTheMapPose) {
  // The same sweep frame placed by two map poses a quarter turn apart.
  OccupancyGrid a = Room(), b = Room();
  const Pose2 origin{0, 0, 0};
  const auto readings = RoomSweep(origin, origin, kHalfSide);
  const SweepEvidence evidence(readings, origin, 0.02, {});
  InsertFreeRaster(a, origin, evidence);
  InsertFreeRaster(b, {0.0, 0.0, kPi / 2}, evidence);
  EXPECT_NEAR(L(a, {0.31, 0.11}), L(b, {-0.11, 0.31}), 1e-6);
  EXPECT_NEAR(L(a, {-0.21, -0.33}), L(b, {0.33, -0.21}), 1e-6);
}

TEST(EvidenceInserterTest, TheArcModelSparesCellsKnownFree) {
  OccupancyGrid grid = Room();
  const BeamModelOptions o;
  const EvidenceArc arc{{0, 0, 0}, 0.5, 1.0};
  // The arc's left half (y > 0) is known free already.
  for (double y = 0.01; y < 0.2; y += 0.02) {
    for (double x = 0.4; x < 0.6; x += 0.02) grid.SetLogOdds(grid.geometry().WorldToCell({x, y}), -3.0);
  }
  InsertArc(grid, {0, 0, 0}, arc, o);
  const double known_free = L(grid, {0.49, 0.07}) - (-3.0);
  const double unknown = L(grid, {0.49, -0.07});
  EXPECT_GT(unknown, 0.5 * o.occupied_log_odds);
  EXPECT_LT(known_free, 0.1 * unknown);
}

// docs/sensor_model.md: an echo says one of the arc's n equally likely cells is occupied, so
// with arc_spread_cells K each cell gets min(1, K / n) of what it would get undiluted.
TEST(EvidenceInserterTest, ALongArcOverUnknownCellsIsDilutedByItsEquallyLikelyCells) {
  for (const double range_m : {0.1, 0.7}) {
    SCOPED_TRACE(::testing::Message() << "range " << range_m << " m");
    BeamModelOptions undiluted;
    undiluted.arc_spread_cells = 0.0;
    BeamModelOptions diluted = undiluted;
    diluted.arc_spread_cells = 8.0;
    OccupancyGrid a = Room(), b = Room();
    const EvidenceArc arc{{0, 0, 0}, range_m, 1.0};
    InsertArc(a, {0, 0, 0}, arc, undiluted);
    InsertArc(b, {0, 0, 0}, arc, diluted);
    // n from the undiluted arc: every cell's share of the largest (all unknown, P 0.5).
    double largest = 0.0, sum = 0.0;
    const GridGeometry& g = a.geometry();
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        largest = std::max(largest, a.LogOdds({x, y}));
        sum += a.LogOdds({x, y});
      }
    }
    ASSERT_GT(largest, 0.0);
    const double n = sum / largest;
    // The long arc is spread over more than 8 cells, the short one over fewer.
    EXPECT_EQ(n > 8.0, range_m > 0.5) << "n " << n;
    const double expected = std::min(1.0, 8.0 / n);
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        EXPECT_NEAR(b.LogOdds({x, y}), expected * a.LogOdds({x, y}), 1e-4) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace nxtmap
