#include "server/session/session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "server/session/scripted_robot.h"

namespace nxtmap {
namespace {

using testing::RequestKind;
using testing::ScriptedRobot;
using testing::ScriptedRobotOptions;
using testing::Segment;
using testing::SquareRoom;

// Small and fast: 20 maps at 4 cm over the seed's 1.6 m arena and its 3 x 3 nodes.
SessionOptions TestOptions() {
  SessionOptions o;
  o.mapping.map_count = 20;
  o.mapping.grid.resolution_m = 0.04;
  return o;
}

// Records every event in order, as text and as data.
struct Recorder : SessionObserver {
  std::vector<std::string> kinds;
  std::vector<NodeReachedEvent> reached;
  std::vector<BlockedEvent> blocked;
  std::vector<SweepDoneEvent> sweeps;
  std::vector<ResampledEvent> resampled;
  std::vector<SynchronisedEvent> synchronised;
  std::vector<Error> errors;
  int finished = 0;
  int snapshots = 0;

  void OnNodeReached(const NodeReachedEvent& e) override { kinds.push_back("reached"); reached.push_back(e); }
  void OnBlocked(const BlockedEvent& e) override { kinds.push_back("blocked"); blocked.push_back(e); }
  void OnSweepDone(const SweepDoneEvent& e) override { kinds.push_back("sweep"); sweeps.push_back(e); }
  void OnResampled(const ResampledEvent& e) override { kinds.push_back("resampled"); resampled.push_back(e); }
  void OnSynchronised(const SynchronisedEvent& e) override { kinds.push_back("sync"); synchronised.push_back(e); }
  void OnFinished(const FinishedEvent&) override { kinds.push_back("finished"); ++finished; }
  void OnError(const Error& e) override { kinds.push_back("error"); errors.push_back(e); }
  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>&) override { ++snapshots; }
};

// The MoveTo targets' positions, in request order.
std::vector<Vec2> MoveTargets(const ScriptedRobot& robot) {
  std::vector<Vec2> out;
  for (const auto& r : robot.requests()) {
    if (r.kind == RequestKind::kMoveTo) out.push_back(r.pose.Position());
  }
  return out;
}

bool Near(Vec2 a, Vec2 b) { return Distance(a, b) < 1e-9; }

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

// A short wall across the path from the centre to the east node: that move is blocked.
std::vector<Segment> RoomWithWallEastOfCentre() {
  std::vector<Segment> walls = SquareRoom(1.6);
  walls.push_back({{0.2, -0.06}, {0.2, 0.06}});
  return walls;
}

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

void ExpectSameMaps(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose, b[i].pose);
    EXPECT_EQ(a[i].weight, b[i].weight);
    const GridGeometry& g = a[i].grid.geometry();
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        const double la = a[i].grid.LogOdds({x, y});
        const double lb = b[i].grid.LogOdds({x, y});
        ASSERT_EQ(la, lb) << "map " << i << " cell " << x << "," << y;
      }
    }
  }
}

TEST(SessionTest, SameSeedGivesBitIdenticalMaps) {
  auto run = [](std::uint64_t seed, int threads) {
    SessionOptions options = TestOptions();
    options.mapping.thread_count = threads;
    auto robot = std::make_unique<ScriptedRobot>(RoomWithWallEastOfCentre(), MakePose(0.0, 0.0, 0.0));
    auto rng = std::make_unique<Rng>(seed);
    auto session = std::make_unique<Session>(options, *robot, *rng);
    session->Run(1000);
    EXPECT_TRUE(session->IsFinished());
    return std::make_tuple(std::move(robot), std::move(rng), std::move(session));
  };
  const auto [robot_a, rng_a, a] = run(42, 1);
  const auto [robot_b, rng_b, b] = run(42, 1);
  const auto [robot_c, rng_c, c] = run(42, 2);
  ExpectSameMaps(a->maps(), b->maps());
  ExpectSameMaps(a->maps(), c->maps());
  EXPECT_EQ(a->snapshot()->estimated_path, b->snapshot()->estimated_path);
  ASSERT_EQ(robot_a->requests().size(), robot_b->requests().size());
  for (std::size_t i = 0; i < robot_a->requests().size(); ++i) {
    EXPECT_EQ(robot_a->requests()[i].pose, robot_b->requests()[i].pose);
  }
  // A different seed gives different maps (the motion noise differs).
  const auto [robot_d, rng_d, d] = run(43, 1);
  bool any_pose_differs = false;
  for (std::size_t i = 0; i < a->maps().size(); ++i) {
    any_pose_differs |= !(a->maps()[i].pose == d->maps()[i].pose);
  }
  EXPECT_TRUE(any_pose_differs);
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
