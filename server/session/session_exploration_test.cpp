// The exploration options of the session (docs/algorithms.md "Exploration strategies",
// "Informative sweeps", "Reaching every node", "Robot time") against the scripted robot:
// what each request was for, fewer readings for the same nodes, the nodes left and why,
// and a frontier exploration of a room whose size the options do not give.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "server/explore/testing/node_grid.h"
#include "server/session/scripted_robot.h"
#include "server/session/session.h"
#include "server/session/testing/session_fixtures.h"

namespace nxtmap {
namespace {

using testing::ScriptedRobot;
using testing::Segment;
using testing::SquareRoom;
using testing::TestOptions;

SessionOptions Informative(SessionOptions o) {
  o.explore.route_order = RouteOrder::kNearest;
  o.explore.sweeps = SweepPolicy::kInformative;
  return o;
}

struct Outcome {
  std::shared_ptr<const SessionSnapshot> last;
  std::map<nxtmap::RequestKind, int> kinds;  // requests by the session's kind
};

Outcome RunSession(const SessionOptions& options, std::vector<Segment> walls) {
  ScriptedRobot robot(std::move(walls), MakePose(0.0, 0.0, 0.0));
  Rng rng(3);
  Session session(options, robot, rng);
  Outcome out;
  while (session.Step()) ++out.kinds[session.snapshot()->last_request];
  EXPECT_TRUE(session.IsFinished()) << ToString(session.phase());
  out.last = session.snapshot();
  return out;
}

// Readings a robot took: the session's sweeps ask for them, the scripted robot answers all.
int Readings(const SessionOptions& options, std::vector<Segment> walls) {
  ScriptedRobot robot(std::move(walls), MakePose(0.0, 0.0, 0.0));
  Rng rng(3);
  Session session(options, robot, rng);
  int readings = 0;
  while (session.Step()) {
    if (session.snapshot()->last_request == nxtmap::RequestKind::kSweep ||
        session.snapshot()->last_request == nxtmap::RequestKind::kRevisitSweep) {
      readings += static_cast<int>(session.snapshot()->last_readings.size());
    }
  }
  return readings;
}

// A wall box around the north-east node (0.3, 0.3) of the default 3 x 3 grid, open nowhere.
std::vector<Segment> RoomWithBoxedCorner() {
  std::vector<Segment> walls = SquareRoom(1.6);
  const double lo = 0.18, hi = 0.42;
  walls.push_back({{lo, lo}, {hi, lo}});
  walls.push_back({{hi, lo}, {hi, hi}});
  walls.push_back({{hi, hi}, {lo, hi}});
  walls.push_back({{lo, hi}, {lo, lo}});
  return walls;
}

TEST(SessionExplorationTest, EveryRequestIsNamedAndTheSeedSweepsAgainAfterABackOff) {
  const Outcome seed = RunSession(TestOptions(), RoomWithBoxedCorner());
  EXPECT_EQ(seed.last->counters.nodes_explored, 8);
  EXPECT_EQ(seed.kinds.count(nxtmap::RequestKind::kNone), 0u);
  EXPECT_EQ(seed.kinds.at(nxtmap::RequestKind::kSweep), 8);  // one first sweep a node
  // The seed sweeps the node it backed off to again.
  EXPECT_GT(seed.last->counters.revisit_sweeps, 0);
  EXPECT_EQ(seed.kinds.at(nxtmap::RequestKind::kRevisitSweep), seed.last->counters.revisit_sweeps);
  EXPECT_EQ(seed.kinds.at(nxtmap::RequestKind::kBlockedMove), seed.last->counters.blocked_moves);
  EXPECT_EQ(seed.kinds.at(nxtmap::RequestKind::kBackOff), seed.last->counters.back_offs);
  EXPECT_EQ(seed.last->counters.skipped_sweeps, 0);
}

TEST(SessionExplorationTest, InformativeSweepsExploreTheSameNodesWithFewerReadings) {
  const SessionOptions seed = TestOptions();
  const SessionOptions informative = Informative(TestOptions());
  const Outcome run = RunSession(informative, SquareRoom(1.6));
  EXPECT_EQ(run.last->counters.nodes_explored, 9);
  EXPECT_EQ(run.last->counters.revisit_sweeps, 0);  // a swept node's surroundings are known
  EXPECT_GT(run.last->counters.partial_sweeps + run.last->counters.skipped_sweeps, 0);
  EXPECT_LT(Readings(informative, SquareRoom(1.6)), Readings(seed, SquareRoom(1.6)));
  EXPECT_LT(Readings(informative, RoomWithBoxedCorner()), Readings(seed, RoomWithBoxedCorner()));
}

TEST(SessionExplorationTest, ABoxedNodeIsTriedFromEveryNeighbourThenReported) {
  const Outcome seed = RunSession(TestOptions(), RoomWithBoxedCorner());
  const SessionCounters& c = seed.last->counters;
  EXPECT_EQ(c.nodes_explored, 8);
  EXPECT_EQ(c.unexplored.Unreachable(), 1);
  // Tried from both its neighbours before it was given up.
  EXPECT_EQ(c.blocked_moves, 2);
  EXPECT_EQ(c.unexplored.Count(NodeLeft::kEveryLinkBlocked), 1);
  EXPECT_EQ(seed.kinds.at(nxtmap::RequestKind::kBackOff), 2);
}

// A wall 5 cm beyond the east node (0.3, 0): the robot's stop leaves it 5 cm short of the
// node when it comes from the west.
std::vector<Segment> RoomWithAWallBeyondTheEastNode() {
  std::vector<Segment> walls = SquareRoom(1.6);
  walls.push_back({{0.35, -0.05}, {0.35, 0.05}});
  return walls;
}

TEST(SessionExplorationTest, AStopWithinArriveWithinOfTheNodeIsAnArrival) {
  SessionOptions o = TestOptions();
  o.explore.arrive_within_m = 0.0;  // the seed's: any stop short is blocked
  const Outcome seed = RunSession(o, RoomWithAWallBeyondTheEastNode());
  EXPECT_EQ(seed.last->counters.nodes_explored, 9);  // reached from the north instead
  EXPECT_GE(seed.last->counters.blocked_moves, 1);
  o.explore.arrive_within_m = 0.08;
  const Outcome near = RunSession(o, RoomWithAWallBeyondTheEastNode());
  EXPECT_EQ(near.last->counters.nodes_explored, 9);
  EXPECT_EQ(near.last->counters.blocked_moves, 0);
  EXPECT_EQ(near.kinds.count(nxtmap::RequestKind::kBackOff), 0u);
  EXPECT_LT(near.last->counters.requests, seed.last->counters.requests);
}

TEST(SessionExplorationTest, ANodeTheMapShowsInsideAnObstacleIsNotDrivenAt) {
  // With informative sweeps the box's walls are on the map before the robot sets out for
  // the boxed node (4 cm cells put the surface band over it): no blocked move at all.
  const Outcome run = RunSession(Informative(TestOptions()), RoomWithBoxedCorner());
  const SessionCounters& c = run.last->counters;
  EXPECT_EQ(c.nodes_explored, 8);
  EXPECT_EQ(c.unexplored.Unreachable(), 1);
  EXPECT_EQ(c.unexplored.Count(NodeLeft::kInsideObstacle), 1);
  EXPECT_EQ(c.blocked_moves, 0);
  EXPECT_EQ(run.kinds.count(nxtmap::RequestKind::kBackOff), 0u);
}

TEST(SessionExplorationTest, AFrontierWithAnAutoAreaStaysInTheRoom) {
  SessionOptions o = Informative(TestOptions());
  o.explore.strategy = ExploreStrategy::kFrontier;
  o.explore.auto_area = true;
  o.mapping.grid.width_m = 3.2;  // the room is 1.2 m across: the grid twice as wide
  o.mapping.grid.height_m = 3.2;
  o.explore.area.width_m = 3.2;
  o.explore.area.height_m = 3.2;
  o.explore.border_m = 0.2;
  const Outcome run = RunSession(o, SquareRoom(1.2));
  const SessionCounters& c = run.last->counters;
  // Nodes at -0.3, 0 and 0.3 fit the room with room for the body; none outside is visited.
  for (const SearchNode& n : run.last->nodes.nodes()) {
    if (!n.explored) continue;
    EXPECT_LE(std::max(std::abs(n.position.x), std::abs(n.position.y)), 0.45);
  }
  EXPECT_GE(c.nodes_explored, 2);
  EXPECT_GT(c.unexplored.Count(NodeLeft::kNeverSeen), 0);  // the grid beyond the walls
  EXPECT_EQ(c.blocked_moves, 0);     // it never drove at a wall the map showed
}

// A robot whose pose drifts once it has been at the east node (0.3, 0): every move from
// there back to the centre is blocked (it drives at the door jamb) until it sweeps after
// two such blocks, the sweep standing for the relocalisation that corrects the pose.
class DriftingAtEast : public Robot {
 public:
  explicit DriftingAtEast(ScriptedRobot& robot) : robot_(robot) {}

  Result<RobotMoveResult> MoveTo(const Pose2& target) override {
    const Pose2 at = robot_.OdomPose();
    const bool from_east = std::hypot(at.x - 0.3, at.y) < 0.05;
    const bool to_centre = std::hypot(target.x, target.y) < 0.05;
    if (drifted_ && from_east && to_centre) {
      ++blocks_;
      log_.push_back("blocked");
      return RobotMoveResult{MoveOutcome::kBlocked, at};
    }
    Result<RobotMoveResult> moved = robot_.MoveTo(target);
    if (moved.ok() && std::hypot(moved->odom_pose.x - 0.3, moved->odom_pose.y) < 0.05) drifted_ = true;
    if (moved.ok() && to_centre && from_east) log_.push_back("through");
    return moved;
  }
  Result<Pose2> GetPose() override { return robot_.GetPose(); }
  Status SetPose(const Pose2& pose) override { return robot_.SetPose(pose); }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override {
    if (blocks_ >= 2 && drifted_) {
      drifted_ = false;
      log_.push_back("relocalised");
    }
    return robot_.Sweep(spec);
  }

  std::string Log() const {
    std::string out;
    for (const std::string& s : log_) out += (out.empty() ? "" : " ") + s;
    return out;
  }

 private:
  ScriptedRobot& robot_;
  bool drifted_ = false;
  int blocks_ = 0;
  std::vector<std::string> log_;
};

TEST(SessionExplorationTest, ALinkOnceDrivenIsRescuedAfterASweepWhereTheRobotStands) {
  for (const int link_tries : {1, 2}) {
    SCOPED_TRACE(::testing::Message() << "link_tries " << link_tries);
    SessionOptions o = Informative(TestOptions());
    const ExploreOptions grid = testing::NodeGrid(3, 1);  // west, centre, east
    o.explore.area = grid.area;
    o.explore.border_m = grid.border_m;
    o.explore.spacing_m = grid.spacing_m;
    o.explore.link_tries = link_tries;
    o.explore.retry_min_nodes = 1;  // the west node behind the link is worth a retry
    ScriptedRobot scripted(SquareRoom(1.6), MakePose(0.0, 0.0, 0.0));
    DriftingAtEast robot(scripted);
    Rng rng(3);
    Session session(o, robot, rng);
    while (session.Step()) {
    }
    ASSERT_TRUE(session.IsFinished()) << ToString(session.phase());
    const SessionCounters& c = session.snapshot()->counters;
    if (link_tries == 1) {
      // The seed's: the link is gone at its first block, and the west node with it.
      EXPECT_EQ(robot.Log(), "blocked");
      EXPECT_EQ(c.nodes_explored, 2);
      continue;
    }
    // Blocked twice (the first try and the retry of the link set aside), gone for good, then
    // rescued: the robot sweeps where it stands and only then sets out, and gets through.
    EXPECT_EQ(robot.Log(), "blocked blocked relocalised through");
    EXPECT_EQ(c.blocked_moves, 2);
    EXPECT_EQ(c.nodes_explored, 3);
  }
}

}  // namespace
}  // namespace nxtmap
