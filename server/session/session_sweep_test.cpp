// What the session does with each sweep: the first applied without weighting, the later
// ones weighted and resampled, and the synchronisation of the robot to the best (or the
// weighted mean) map's pose after every sweep.

#include "server/session/session.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "server/session/scripted_robot.h"
#include "server/session/testing/session_fixtures.h"

namespace nxtmap {
namespace {

using testing::Recorder;
using testing::RequestKind;
using testing::ScriptedRobot;
using testing::ScriptedRobotOptions;
using testing::SquareRoom;
using testing::TestOptions;

TEST(SessionTest, WeightsAndResamplesWhereWallsAreInRange) {
  // A 1.1 m room: from every node some wall is within the sonar's 0.5 m, so sweeps weigh
  // the maps and some pass the seed's threshold of 0.7.
  ScriptedRobot robot(SquareRoom(1.1), MakePose(0.0, 0.0, 0.0));
  Rng rng(7);
  Session session(TestOptions(), robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished());
  int resamplings = 0;
  for (const ResampledEvent& e : rec.resampled) resamplings += e.result.resampled ? 1 : 0;
  EXPECT_GE(resamplings, 1);
  for (std::size_t i = 1; i < rec.sweeps.size(); ++i) {
    const SweepDoneEvent& e = rec.sweeps[i];
    ASSERT_EQ(e.weights.size(), 20u);
    for (double w : e.weights) {
      EXPECT_GE(w, 0.0);
      EXPECT_LE(w, 1.0);
    }
    EXPECT_GT(e.effective_sample_size, 0.0);
    EXPECT_LE(e.effective_sample_size, 20.0 + 1e-9);
  }
  const auto snap = session.snapshot();
  // The best map's weight is the highest of the snapshot's weights.
  for (const MapSummary& m : snap->maps) EXPECT_LE(m.weight, snap->maps[snap->best_index].weight);
  EXPECT_EQ(snap->counters.nodes_explored, 9);
}

TEST(SessionTest, FirstSweepIsAppliedWithoutWeightingOrResampling) {
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(11);
  Session session(TestOptions(), robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  session.Step();  // SetPose(start)
  session.Step();  // first sweep
  ASSERT_EQ(rec.sweeps.size(), 1u);
  EXPECT_FALSE(rec.sweeps[0].weighted);
  EXPECT_TRUE(rec.resampled.empty());
  const auto snap = session.snapshot();
  for (const MapSummary& m : snap->maps) {
    EXPECT_EQ(m.weight, 0.0);
    EXPECT_EQ(m.pose, MakePose(0.0, 0.0, 0.0));
  }
  // The readings were applied: every map's grid is touched, and all are the same.
  EXPECT_GT(snap->best_grid.TouchedTileCount(), 0u);
  const ParticleSet& maps = session.maps();
  for (std::size_t i = 1; i < maps.size(); ++i) {
    maps[i].grid.ForEachTouchedCell([&](CellIndex c, double l) {
      ASSERT_EQ(l, maps[0].grid.LogOdds(c));
    });
  }
  EXPECT_EQ(snap->counters.sweeps, 1);
  EXPECT_TRUE(snap->nodes.IsExplored(snap->nodes.CentreNode()));
  // The first weighted sweep comes only after the first move, with a resampling.
  session.Run(1000);
  ASSERT_GE(rec.sweeps.size(), 2u);
  for (std::size_t i = 1; i < rec.sweeps.size(); ++i) EXPECT_TRUE(rec.sweeps[i].weighted);
  EXPECT_EQ(rec.resampled.size(), rec.sweeps.size() - 1);
  const auto first_reached =
      std::find(rec.kinds.begin(), rec.kinds.end(), std::string("reached"));
  const auto first_resampled =
      std::find(rec.kinds.begin(), rec.kinds.end(), std::string("resampled"));
  EXPECT_LT(first_reached - rec.kinds.begin(), first_resampled - rec.kinds.begin());
}

TEST(SessionTest, SynchronisesToTheBestMapAfterEverySweep) {
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(5);
  Session session(TestOptions(), robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  std::vector<Pose2> best_after_sweep;
  // Step by hand: after each sweep's GetPose, the next request is SetPose with the best
  // map's pose of that moment.
  while (!session.IsFinished() && !session.IsFailed()) {
    const bool syncing = session.phase() == SessionPhase::kSynchronise;
    const Pose2 best = session.maps().Best().pose;
    session.Step();
    if (syncing) {
      ASSERT_EQ(robot.requests().back().kind, RequestKind::kSetPose);
      const Pose2 set = robot.requests().back().pose;
      // The scripted robot ends a sweep where it began, so SetPose gets the best pose
      // (the first sync only to rounding: the start frame's Compose/Inverse).
      EXPECT_NEAR(set.x, best.x, 1e-12);
      EXPECT_NEAR(set.y, best.y, 1e-12);
      EXPECT_NEAR(AngleDiff(set.theta, best.theta), 0.0, 1e-12);
      best_after_sweep.push_back(best);
      // The maps' odometry reference is the synchronised pose.
      EXPECT_EQ(session.maps().odom_reference(), best);
    }
  }
  ASSERT_TRUE(session.IsFinished());
  const auto snap = session.snapshot();
  EXPECT_EQ(static_cast<int>(best_after_sweep.size()), snap->counters.sweeps);
  EXPECT_EQ(rec.synchronised.size(), best_after_sweep.size());
  for (std::size_t i = 0; i < rec.synchronised.size(); ++i) {
    EXPECT_EQ(rec.synchronised[i].best_pose, best_after_sweep[i]);
  }
  // Events of one sweep arrive in order: sweep, resampled, sync.
  for (std::size_t i = 0; i + 2 < rec.kinds.size(); ++i) {
    if (rec.kinds[i] == "sweep" && i > 0) {
      EXPECT_EQ(rec.kinds[i + 1], "resampled");
      EXPECT_EQ(rec.kinds[i + 2], "sync");
    }
  }
  // Without synchronisation the robot's odometry would be the dead-reckoned path; with it,
  // every SetPose re-anchors it (the robot's odometry ends at the last synced pose).
  EXPECT_NEAR(Distance(robot.OdomPose().Position(), robot.requests().back().pose.Position()), 0.0,
              1e-12);
}

TEST(SessionTest, WeightedMeanOptionSynchronisesToTheMeanPose) {
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(5);
  SessionOptions options = TestOptions();
  options.synchronise_to = SynchroniseTo::kWeightedMean;
  Session session(options, robot, rng);
  int syncs = 0;
  bool differs_from_best = false;
  while (!session.IsFinished() && !session.IsFailed()) {
    const bool syncing = session.phase() == SessionPhase::kSynchronise;
    const Pose2 mean = session.maps().WeightedMeanPose();
    const Pose2 best = session.maps().Best().pose;
    session.Step();
    if (syncing) {
      ++syncs;
      ASSERT_EQ(robot.requests().back().kind, RequestKind::kSetPose);
      const Pose2 set = robot.requests().back().pose;
      EXPECT_NEAR(set.x, mean.x, 1e-12);
      EXPECT_NEAR(set.y, mean.y, 1e-12);
      EXPECT_NEAR(AngleDiff(set.theta, mean.theta), 0.0, 1e-12);
      EXPECT_EQ(session.maps().odom_reference(), mean);
      differs_from_best |= Distance(mean.Position(), best.Position()) > 1e-6;
    }
  }
  ASSERT_TRUE(session.IsFinished());
  EXPECT_GT(syncs, 1);
  EXPECT_TRUE(differs_from_best);  // otherwise the test could not tell the options apart
}

TEST(SessionTest, SynchronisingCarriesTheBestPoseThroughTheSweepTurn) {
  ScriptedRobotOptions ro;
  ro.sweep_returns = false;  // the robot stays at the last reading's heading
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0), ro);
  Rng rng(5);
  const SessionOptions options = TestOptions();
  Session session(options, robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
  const double turn = (options.sweep.count - 1) * options.sweep.step_rad;  // 330 degrees
  ASSERT_FALSE(rec.synchronised.empty());
  for (const SynchronisedEvent& e : rec.synchronised) {
    EXPECT_NEAR(e.set_pose.x, e.best_pose.x, 1e-9);
    EXPECT_NEAR(e.set_pose.y, e.best_pose.y, 1e-9);
    EXPECT_NEAR(AngleDiff(e.set_pose.theta, e.best_pose.theta + turn), 0.0, 1e-9);
  }
  EXPECT_EQ(session.snapshot()->counters.nodes_explored, 9);
  // Dead reckoning follows the sweeps' turns too.
  const Pose2 dead_reckoned = session.snapshot()->odometry_path.back();
  EXPECT_NEAR(Distance(dead_reckoned.Position(), robot.true_pose().Position()), 0.0, 1e-9);
  EXPECT_NEAR(AngleDiff(dead_reckoned.theta, robot.true_pose().theta), 0.0, 1e-9);
}

}  // namespace
}  // namespace nxtmap
