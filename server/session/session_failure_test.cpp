// When things go wrong: a blocked move (the connection removed, a back-off, a new route),
// a node that cannot be reached, and a robot whose request fails (the session stops in the
// failed state, keeping what it had done).

#include "server/session/session.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "server/session/scripted_robot.h"
#include "server/session/testing/session_fixtures.h"

namespace nxtmap {
namespace {

using testing::Near;
using testing::Recorder;
using testing::RequestKind;
using testing::RoomWithWallEastOfCentre;
using testing::ScriptedRobot;
using testing::ScriptedRobotOptions;
using testing::Segment;
using testing::SquareRoom;
using testing::TestOptions;

TEST(SessionTest, BlockedMoveRemovesConnectionBacksOffAndReplans) {
  ScriptedRobot robot(RoomWithWallEastOfCentre(), MakePose(0.0, 0.0, 0.0));
  Rng rng(9);
  Session session(TestOptions(), robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
  const auto snap = session.snapshot();
  const SearchNodes& nodes = snap->nodes;
  const NodeId centre = nodes.CentreNode();
  const NodeId east = *nodes.Find(1, 0);

  ASSERT_EQ(rec.blocked.size(), 1u);
  EXPECT_EQ(rec.blocked[0].from, centre);
  EXPECT_EQ(rec.blocked[0].to, east);
  EXPECT_FALSE(rec.blocked[0].backing_off);
  EXPECT_EQ(snap->counters.blocked_moves, 1);
  EXPECT_FALSE(nodes.Connected(centre, east));
  EXPECT_EQ(nodes.Connections().size(), 11u);
  // Still every node: the east node is reached round the wall.
  EXPECT_EQ(snap->counters.nodes_explored, 9);

  // The first move (east) is blocked; the next MoveTo goes back to the centre, then the
  // robot sweeps there, synchronises and takes a new route (north, the next neighbour).
  const auto& req = robot.requests();
  ASSERT_GE(req.size(), 12u);
  EXPECT_EQ(req[4].kind, RequestKind::kMoveTo);
  EXPECT_TRUE(Near(req[4].pose.Position(), nodes.node(east).position));
  EXPECT_EQ(req[5].kind, RequestKind::kMoveTo);
  EXPECT_TRUE(Near(req[5].pose.Position(), nodes.node(centre).position));
  EXPECT_EQ(req[6].kind, RequestKind::kSweep);
  EXPECT_EQ(req[7].kind, RequestKind::kGetPose);
  EXPECT_EQ(req[8].kind, RequestKind::kSetPose);
  EXPECT_EQ(req[9].kind, RequestKind::kMoveTo);
  EXPECT_TRUE(Near(req[9].pose.Position(), nodes.node(*nodes.Find(0, 1)).position));
  // The blocked connection is never tried again: no later MoveTo sets out from the
  // centre towards the east node.
  Vec2 at = nodes.node(centre).position;
  int moves_to_east = 0;
  for (std::size_t i = 4; i < req.size(); ++i) {
    if (req[i].kind != RequestKind::kMoveTo) continue;
    const bool to_east = Near(req[i].pose.Position(), nodes.node(east).position);
    moves_to_east += to_east ? 1 : 0;
    if (i > 4) {
      EXPECT_FALSE(Near(at, nodes.node(centre).position) && to_east) << "request " << i;
    }
    if (req[i].outcome == MoveOutcome::kArrived) at = req[i].pose.Position();
  }
  EXPECT_GE(moves_to_east, 2);  // the blocked one, and one round the wall
  // Event order of the block: blocked, then (after the back-off) sweep, resampled, sync.
  const auto it = std::find(rec.kinds.begin(), rec.kinds.end(), std::string("blocked"));
  ASSERT_NE(it, rec.kinds.end());
  ASSERT_LT(it + 3, rec.kinds.end());
  EXPECT_EQ(*(it + 1), "sweep");
  EXPECT_EQ(*(it + 2), "resampled");
  EXPECT_EQ(*(it + 3), "sync");
}

TEST(SessionTest, UnreachableNodeIsLeftUnexplored) {
  // Walls fence off the south-west corner node: both of its connections are blocked.
  std::vector<Segment> walls = SquareRoom(1.6);
  walls.push_back({{-0.5, -0.15}, {-0.15, -0.15}});
  walls.push_back({{-0.15, -0.5}, {-0.15, -0.15}});
  ScriptedRobot robot(walls, MakePose(0.0, 0.0, 0.0));
  Rng rng(21);
  Session session(TestOptions(), robot, rng);
  session.Run(1000);
  ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
  const auto snap = session.snapshot();
  const NodeId sw = *snap->nodes.Find(-1, -1);
  EXPECT_FALSE(snap->nodes.IsExplored(sw));
  EXPECT_EQ(snap->counters.nodes_explored, 8);
  EXPECT_EQ(snap->counters.blocked_moves, 2);
  EXPECT_TRUE(snap->nodes.ConnectedNodes(sw).empty());
}

TEST(SessionTest, RobotErrorStopsInFailedStateKeepingTheRecord) {
  ScriptedRobotOptions ro;
  ro.fail_at = 12;  // the MoveTo to the third node (4 requests at the start, 4 a node)
  ro.error = MakeError(ErrorCode::kDisconnected, "link lost");
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0), ro);
  Rng rng(13);
  Session session(TestOptions(), robot, rng);
  Recorder rec;
  session.AddObserver(&rec);
  const int steps = session.Run(1000);
  EXPECT_EQ(steps, 13);
  ASSERT_TRUE(session.IsFailed());
  EXPECT_FALSE(session.IsFinished());
  EXPECT_FALSE(session.Step());
  EXPECT_EQ(robot.requests().size(), 13u);
  ASSERT_TRUE(session.error().has_value());
  EXPECT_EQ(session.error()->code, ErrorCode::kDisconnected);
  ASSERT_EQ(rec.errors.size(), 1u);
  EXPECT_EQ(rec.errors[0].message, "link lost");
  const auto snap = session.snapshot();
  EXPECT_EQ(snap->phase, SessionPhase::kFailed);
  ASSERT_TRUE(snap->error.has_value());
  EXPECT_EQ(snap->error->message, "link lost");
  // What was done before the error is kept: the start sweep and two nodes' sweeps.
  EXPECT_EQ(snap->counters.sweeps, 3);
  EXPECT_EQ(snap->counters.nodes_explored, 3);
  EXPECT_EQ(snap->counters.requests, 13);
  EXPECT_EQ(snap->last_readings.size(), 23u);
  EXPECT_GT(snap->best_grid.TouchedTileCount(), 0u);
  EXPECT_EQ(snap->maps.size(), 20u);
}

TEST(SessionTest, ErrorOnTheFirstRequest) {
  ScriptedRobotOptions ro;
  ro.fail_at = 0;
  ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0), ro);
  Rng rng(1);
  Session session(TestOptions(), robot, rng);
  EXPECT_TRUE(session.Step());
  EXPECT_TRUE(session.IsFailed());
  EXPECT_EQ(session.snapshot()->error->code, ErrorCode::kTimeout);
  EXPECT_EQ(session.snapshot()->counters.sweeps, 0);
}

TEST(SessionTest, BlockedBackOffIsRetriedThenSweepsWhereItStands) {
  // Request 4 is the first MoveTo (east); 5 and 6 are the moves back to the centre.
  ScriptedRobotOptions ro;
  ro.blocked_at = {4, 5, 6};
  {
    ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0), ro);
    Rng rng(2);
    SessionOptions options = TestOptions();
    options.max_back_off_attempts = 3;  // the third back-off (request 7) arrives
    Session session(options, robot, rng);
    Recorder rec;
    session.AddObserver(&rec);
    session.Run(1000);
    ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
    ASSERT_EQ(rec.blocked.size(), 3u);
    EXPECT_FALSE(rec.blocked[0].backing_off);
    EXPECT_TRUE(rec.blocked[1].backing_off);
    EXPECT_TRUE(rec.blocked[2].backing_off);
    EXPECT_EQ(rec.blocked[1].to, session.nodes().CentreNode());
    EXPECT_EQ(session.snapshot()->counters.blocked_moves, 1);
    EXPECT_EQ(robot.requests()[8].kind, RequestKind::kSweep);
  }
  {
    ScriptedRobot robot(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0), ro);
    Rng rng(2);
    SessionOptions options = TestOptions();
    options.max_back_off_attempts = 2;
    Session session(options, robot, rng);
    Recorder rec;
    session.AddObserver(&rec);
    session.Run(1000);
    // Two blocked moves back, then a sweep where the robot stands (request 7), and the
    // session goes on to finish instead of failing.
    ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
    ASSERT_GE(robot.requests().size(), 9u);
    EXPECT_EQ(robot.requests()[7].kind, RequestKind::kSweep);
    ASSERT_GE(rec.blocked.size(), 3u);
    EXPECT_TRUE(rec.blocked[2].backing_off);
    EXPECT_FALSE(session.IsFailed());
  }
}

}  // namespace
}  // namespace nxtmap
