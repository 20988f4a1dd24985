#include "server/mapping/evidence_inserter.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace nxtmap
