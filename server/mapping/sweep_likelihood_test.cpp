#include "server/mapping/sweep_likelihood.h"

#include <gtest/gtest.h>

#include "server/mapping/evidence_inserter.h"
#include "server/mapping/scan_matcher.h"
#include "server/mapping/testing/room_sweep.h"

namespace nxtmap {
namespace {

using test_data::RoomSweep;

constexpr double kHalfSide = 0.6;

// A map of the room from sweeps at three places, at their true poses.
OccupancyGrid MappedRoom() {
  OccupancyGrid grid(GridGeometry::Centred({0, 0}, GridOptions{0.02, 1.6, 1.6}));
  for (const Pose2 p : {Pose2{0, 0, 0}, Pose2{0.2, 0.1, 0.5}, Pose2{-0.2, -0.15, -1.0}}) {
    const auto readings = RoomSweep(p, p, kHalfSide);
    InsertSweepEvidence(grid, p, SweepEvidence(readings, p, 0.02, {}));
  }
  return grid;
}

// A flat wall answers the same to any heading that keeps its nearest point in the cone, so a
// sweep tells positions apart much better than headings: only positions are asserted here.
TEST(SweepLikelihoodTest, TheTruePoseIsLikelierThanAShiftedOne) {
  const OccupancyGrid grid = MappedRoom();
  const Pose2 truth{0.1, -0.1, 0.3};
  const auto readings = RoomSweep(truth, truth, kHalfSide);
  const SweepEvidence evidence(readings, truth, 0.02, {});
  const SweepScorer scorer(evidence, {});
  const double at_truth = scorer.LogLikelihood(grid, truth);
  for (const double d : {-0.04, 0.04}) {
    EXPECT_GT(at_truth, scorer.LogLikelihood(grid, {truth.x + d, truth.y, truth.theta}) + 0.5) << d;
    EXPECT_GT(at_truth, scorer.LogLikelihood(grid, {truth.x, truth.y + d, truth.theta}) + 0.5) << d;
  }
  EXPECT_GT(at_truth, scorer.LogLikelihood(grid, {truth.x + 0.02, truth.y, truth.theta}));
  EXPECT_GT(at_truth, scorer.LogLikelihood(grid, {truth.x - 0.02, truth.y, truth.theta}));
}

TEST(SweepLikelihoodTest, AnUnknownMapTellsNoPoseApart) {
  const OccupancyGrid grid(GridGeometry::Centred({0, 0}, GridOptions{0.02, 1.6, 1.6}));
  const Pose2 truth{0.1, -0.1, 0.3};
  const auto readings = RoomSweep(truth, truth, kHalfSide);
  const SweepEvidence evidence(readings, truth, 0.02, {});
  const SweepScorer scorer(evidence, {});
  EXPECT_DOUBLE_EQ(scorer.LogLikelihood(grid, truth), scorer.LogLikelihood(grid, {0.3, 0.2, 2.0}));
}

TEST(ScanMatcherTest, FindsThePoseFromAFewCentimetresAndDegreesOff) {
  const OccupancyGrid grid = MappedRoom();
  const Pose2 truth{0.1, -0.1, 0.3};
  const auto readings = RoomSweep(truth, truth, kHalfSide);
  const SweepEvidence evidence(readings, truth, 0.02, {});
  const SweepScorer scorer(evidence, {});
  const Pose2 start{0.14, -0.13, 0.3 + DegToRad(2.5)};
  const MatchResult m = MatchSweep(scorer, grid, start, {});
  EXPECT_LT(std::hypot(m.pose.x - truth.x, m.pose.y - truth.y), 0.015);
  EXPECT_LE(std::abs(AngleDiff(m.pose.theta, truth.theta)), DegToRad(2.5) + 1e-9);  // no worse
  EXPECT_GT(m.log_likelihood, scorer.LogLikelihood(grid, start));
  EXPECT_LE(m.evaluations, ScanMatchOptions{}.max_evaluations);

  ScanMatchOptions off;
  off.enabled = false;
  EXPECT_EQ(MatchSweep(scorer, grid, start, off).pose, start);
}

}  // namespace
}  // namespace nxtmap
