// The session's flow (seed Figure 4.2) in an open room: every reachable node visited, the
// start heading, the order of the requests, and what the snapshots show and keep.

#include "server/session/session.h"

#include <gtest/gtest.h>

#include <set>

#include "server/session/scripted_robot.h"
#include "server/session/testing/session_fixtures.h"

namespace nxtmap {
namespace {

using testing::Near;
using testing::Recorder;
using testing::RequestKind;
using testing::ScriptedRobot;
using testing::SquareRoom;
using testing::TestOptions;

// The MoveTo targets' positions, in request order.
std::vector<Vec2> MoveTargets(const ScriptedRobot& robot) {
  std::vector<Vec2> out;
  for (const auto& r : robot.requests()) {
    if (r.kind == RequestKind::kMoveTo) out.push_back(r.pose.Position());
  }
  return out;
}

TEST(SessionTest, VisitsEveryReachableNodeInAnOpenRoom) {
  const SessionOptions options = TestOptions();
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(7);
  Session session(options, robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  const int steps = session.Run(1000);
  ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
  EXPECT_FALSE(session.Step());  // a finished session does nothing

  const auto snap = session.snapshot();
  EXPECT_EQ(snap->phase, SessionPhase::kFinished);
  EXPECT_EQ(snap->counters.nodes_total, 9);
  EXPECT_EQ(snap->counters.nodes_explored, 9);
  EXPECT_EQ(snap->counters.blocked_moves, 0);
  EXPECT_EQ(snap->counters.requests, steps);
  EXPECT_EQ(static_cast<int>(robot.requests().size()), steps);
  for (const SearchNode& n : snap->nodes.nodes()) EXPECT_TRUE(n.explored);
  // Every node reached at least once; every MoveTo aims at a node position.
  std::set<NodeId> reached;
  for (const auto& e : rec.reached) reached.insert(e.node);
  EXPECT_EQ(reached.size(), 8u);  // all but the start node
  for (Vec2 t : MoveTargets(robot)) {
    bool at_node = false;
    for (const SearchNode& n : snap->nodes.nodes()) at_node |= Near(t, n.position);
    EXPECT_TRUE(at_node);
  }
  // One sweep at the start, then one per node reached.
  EXPECT_EQ(snap->counters.sweeps, 1 + static_cast<int>(rec.reached.size()));
  EXPECT_EQ(rec.finished, 1);
  EXPECT_EQ(rec.kinds.back(), "finished");
  EXPECT_EQ(rec.snapshots, steps);
  EXPECT_EQ(snap->estimated_path.size(), static_cast<std::size_t>(snap->counters.sweeps));
  EXPECT_EQ(snap->last_readings.size(), 23u);
  EXPECT_FALSE(snap->error.has_value());
  // The robot really went round: the true pose ends near a node, not at the start.
  EXPECT_GT(Norm(robot.true_pose().Position()), 0.2);
  // Its odometry is perfect and it started at the map's origin, so dead reckoning through
  // every re-anchoring SetPose ends exactly where it truly is.
  const Pose2 dead_reckoned = snap->odometry_path.back();
  EXPECT_NEAR(Distance(dead_reckoned.Position(), robot.true_pose().Position()), 0.0, 1e-9);
  EXPECT_NEAR(AngleDiff(dead_reckoned.theta, robot.true_pose().theta), 0.0, 1e-9);
}

// A robot that starts facing +y (start_heading 90 degrees): the maps start there too, so
// the session's frame is the room's: it is told its start pose with that heading, visits
// every node at the room's positions, and its dead reckoning ends where it truly is.
TEST(SessionTest, StartHeadingPutsTheMapsInTheRoomsFrame) {
  SessionOptions options = TestOptions();
  options.start_heading_rad = DegToRad(90.0);
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, DegToRad(90.0)));
  Rng rng(7);
  Session session(options, robot, rng);
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
  ASSERT_FALSE(robot.requests().empty());
  EXPECT_EQ(robot.requests()[0].kind, RequestKind::kSetPose);
  EXPECT_EQ(robot.requests()[0].pose, MakePose(0.0, 0.0, DegToRad(90.0)));
  const auto snap = session.snapshot();
  EXPECT_EQ(snap->counters.nodes_explored, 9);
  EXPECT_EQ(snap->counters.blocked_moves, 0);
  const Pose2 dead_reckoned = snap->odometry_path.back();
  EXPECT_NEAR(Distance(dead_reckoned.Position(), robot.true_pose().Position()), 0.0, 1e-9);
  EXPECT_NEAR(AngleDiff(dead_reckoned.theta, robot.true_pose().theta), 0.0, 1e-9);
  // (With the maps at heading 0 instead, the map frame would be the room's turned by 90
  // degrees and these positions would differ.)
  EXPECT_GT(Norm(robot.true_pose().Position()), 0.2);
}

TEST(SessionTest, RequestSequenceFollowsFigure42) {
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(3);
  Session session(TestOptions(), robot, rng);
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished());
  const auto& req = robot.requests();
  ASSERT_GE(req.size(), 4u);
  // SetPose(start), Sweep, GetPose, SetPose(sync), then per node MoveTo, Sweep, GetPose, SetPose.
  EXPECT_EQ(req[0].kind, RequestKind::kSetPose);
  EXPECT_EQ(req[0].pose, MakePose(0.0, 0.0, 0.0));
  EXPECT_EQ(req[1].kind, RequestKind::kSweep);
  EXPECT_EQ(req[2].kind, RequestKind::kGetPose);
  EXPECT_EQ(req[3].kind, RequestKind::kSetPose);
  ASSERT_EQ((req.size() - 4) % 4, 0u);
  for (std::size_t i = 4; i < req.size(); i += 4) {
    EXPECT_EQ(req[i].kind, RequestKind::kMoveTo);
    EXPECT_EQ(req[i + 1].kind, RequestKind::kSweep);
    EXPECT_EQ(req[i + 2].kind, RequestKind::kGetPose);
    EXPECT_EQ(req[i + 3].kind, RequestKind::kSetPose);
  }
}

TEST(SessionTest, SnapshotsAreImmutableAndKeptByTheirHolders) {
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(17);
  Session session(TestOptions(), robot, rng);
  session.Run(2);  // SetPose, first sweep
  const std::shared_ptr<const SessionSnapshot> early = session.snapshot();
  const int early_tiles = static_cast<int>(early->best_grid.TouchedTileCount());
  std::vector<double> early_cells;
  early->best_grid.ForEachTouchedCell([&](CellIndex, double l) { early_cells.push_back(l); });
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished());
  // The early snapshot still shows the grid after the first sweep, although the maps
  // have taken eight more sweeps since (copy-on-write: the session's writes cloned tiles).
  EXPECT_EQ(early->counters.sweeps, 1);
  EXPECT_EQ(static_cast<int>(early->best_grid.TouchedTileCount()), early_tiles);
  std::vector<double> again;
  early->best_grid.ForEachTouchedCell([&](CellIndex, double l) { again.push_back(l); });
  EXPECT_EQ(again, early_cells);
  EXPECT_NE(session.snapshot().get(), early.get());
  EXPECT_EQ(session.snapshot()->counters.sweeps, 9);
}

TEST(SessionTest, TargetAndRouteInSnapshot) {
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
  Rng rng(19);
  Session session(TestOptions(), robot, rng);
  session.Run(4);  // up to the first synchronisation, which plans the first route
  const auto snap = session.snapshot();
  EXPECT_EQ(snap->phase, SessionPhase::kMoveToNode);
  ASSERT_TRUE(snap->target_node.has_value());
  EXPECT_EQ(*snap->target_node, *snap->nodes.Find(1, 0));
  EXPECT_EQ(snap->route, std::vector<NodeId>{*snap->nodes.Find(1, 0)});
  EXPECT_EQ(snap->odometry_path.size(), 2u);  // the start and the pose after the sweep
}

}  // namespace
}  // namespace nxtmap
