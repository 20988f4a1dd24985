#include "server/app/protocol_robot.h"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/memory_stream.h"
#include "server/app/replay_robot.h"
#include "server/app/robot_link.h"
#include "server/app/session_log.h"

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;

// A robot end that answers each delivered command with `answer` (nothing when it returns
// false), on its own thread, until the test ends.
class FakeRobotEnd {
 public:
  using Answer = std::function<bool(protocol::Connection&, const protocol::Message&)>;
  FakeRobotEnd(ByteStream& stream, Answer answer)
      : connection_(stream, clock_), answer_(std::move(answer)), thread_([this] { Run(); }) {}
  ~FakeRobotEnd() {
    stop_ = true;
    thread_.join();
  }

 private:
  void Run() {
    while (!stop_) {
      Result<std::optional<protocol::Message>> got = connection_.Receive(20ms);
      if (!got.ok()) return;
      if (!got->has_value() || std::holds_alternative<protocol::Heartbeat>(**got)) continue;
      if (std::holds_alternative<protocol::Hello>(**got)) {
        (void)connection_.SendReliable(protocol::HelloAck{});
        continue;
      }
      answer_(connection_, **got);
    }
  }
  SteadyClock clock_;
  protocol::Connection connection_;
  Answer answer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Link {
  std::unique_ptr<ByteStream> server, robot;
  Link() {
    auto pair = MakeMemoryStreamPair("test");
    server = std::move(pair.first);
    robot = std::move(pair.second);
  }
};

bool AnswerEverything(protocol::Connection& c, const protocol::Message& m) {
  if (const auto* move = std::get_if<protocol::MoveTo>(&m)) {
    const bool blocked = move->target.x > 1.0;
    (void)c.SendReliable(protocol::MoveResult{
        blocked ? protocol::MoveOutcome::kBlocked : protocol::MoveOutcome::kArrived,
        blocked ? Pose2{0.5, 0.0, 0.0} : move->target});
  } else if (std::holds_alternative<protocol::GetPose>(m)) {
    (void)c.SendReliable(protocol::PoseReport{{0.1, 0.2, 0.3}});
  } else if (const auto* set = std::get_if<protocol::SetPose>(&m)) {
    (void)c.SendReliable(protocol::PoseReport{set->pose});
  } else if (const auto* sweep = std::get_if<protocol::SweepRequest>(&m)) {
    std::vector<SonarReading> readings;
    for (int i = 0; i < sweep->count; ++i) {
      readings.push_back({0.0,
                          i % 3 == 0 ? std::nullopt : std::optional<double>(0.1 + 0.01 * i),
                          {0.0, 0.0, NormaliseAngle(i * sweep->step_rad)}});
    }
    (void)protocol::SendSweep(c, readings);
  } else if (std::holds_alternative<protocol::Stop>(m)) {
    (void)c.SendReliable(protocol::PoseReport{{0.0, 0.0, 0.0}});
  }
  return true;
}

TEST(ProtocolRobotTest, AnswersEveryRequestOverTheLink) {
  Link link;
  FakeRobotEnd robot_end(*link.robot, AnswerEverything);
  SteadyClock clock;
  protocol::Connection connection(*link.server, clock);
  ProtocolRobot robot(connection);

  Result<RobotMoveResult> arrived = robot.MoveTo({0.3, 0.0, 0.0});
  ASSERT_TRUE(arrived.ok()) << arrived.error().ToString();
  EXPECT_EQ(arrived->outcome, MoveOutcome::kArrived);
  EXPECT_NEAR(arrived->odom_pose.x, 0.3, 1e-3);  // millimetres on the wire

  Result<RobotMoveResult> blocked = robot.MoveTo({1.5, 0.0, 0.0});
  ASSERT_TRUE(blocked.ok());
  EXPECT_EQ(blocked->outcome, MoveOutcome::kBlocked);
  EXPECT_NEAR(blocked->odom_pose.x, 0.5, 1e-3);

  Result<Pose2> pose = robot.GetPose();
  ASSERT_TRUE(pose.ok());
  EXPECT_NEAR(pose->y, 0.2, 1e-3);
  EXPECT_TRUE(robot.SetPose({1.0, 1.0, 0.5}).ok());

  Result<std::vector<SonarReading>> sweep = robot.Sweep({7, 0.25});
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  ASSERT_EQ(sweep->size(), 7u);
  EXPECT_FALSE((*sweep)[0].range_m.has_value());
  ASSERT_TRUE((*sweep)[1].range_m.has_value());
  EXPECT_NEAR(*(*sweep)[1].range_m, 0.11, 0.006);  // centimetres on the wire
  EXPECT_TRUE(robot.Stop().ok());
}

TEST(ProtocolRobotTest, RefusalIsADeviceErrorNamingTheCommand) {
  Link link;
  FakeRobotEnd robot_end(*link.robot, [](protocol::Connection& c, const protocol::Message&) {
    (void)c.SendReliable(protocol::ErrorMessage{protocol::ErrorKind::kHardware, "motor B stalled"});
    return true;
  });
  SteadyClock clock;
  protocol::Connection connection(*link.server, clock);
  ProtocolRobot robot(connection);
  Result<RobotMoveResult> r = robot.MoveTo({0.3, 0.0, 0.0});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDevice);
  EXPECT_NE(r.error().message.find("MOVE_TO (0.300, 0.000, 0.0 deg)"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("motor B stalled"), std::string::npos) << r.error().message;
}

// A link to a robot end that acknowledges every command and answers none.
struct SilentRobotLink {
  Link link;
  FakeRobotEnd robot_end{*link.robot,
                         [](protocol::Connection&, const protocol::Message&) { return false; }};
  SteadyClock clock;
  protocol::Connection connection{*link.server, clock};
};

TEST(ProtocolRobotTest, SilentRobotTimesOutNamingTheCommand) {
  SilentRobotLink silent;
  ProtocolRobotOptions options;
  options.reply_timeout = 300ms;
  ProtocolRobot robot(silent.connection, options);
  Result<Pose2> r = robot.GetPose();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kTimeout);
  EXPECT_NE(r.error().message.find("GET_POSE"), std::string::npos) << r.error().message;
}

TEST(ProtocolRobotTest, StopFlagCutsAWaitShort) {
  SilentRobotLink silent;
  std::atomic<bool> stop{false};
  ProtocolRobot robot(silent.connection, {}, &stop);  // a 60 s move timeout
  std::thread stopper([&] {
    std::this_thread::sleep_for(200ms);
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  Result<RobotMoveResult> r = robot.MoveTo({0.3, 0.0, 0.0});
  stopper.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
  EXPECT_EQ(r.error().message.rfind("MOVE_TO (0.300, 0.000, 0.0 deg): cancelled: stopped on "
                                    "request while waiting for MOVE_RESULT",
                                    0),
            0u)
      << r.error().message;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

// A live exchange recorded through the frame tap replays to the same answers, and a
// request that differs from the log's is refused as a divergence.
TEST(ReplayRobotTest, AnswersFromTheLoggedFramesAndDetectsDivergence) {
  const std::string path = ::testing::TempDir() + "/replay_robot_test.log";
  SteadyClock clock;
  std::vector<std::vector<SonarReading>> live_sweeps;
  Result<RobotMoveResult> live_move = MakeError(ErrorCode::kInternal, "unset");
  {
    auto log = SessionLogWriter::Open(path, clock);
    ASSERT_TRUE(log.ok());
    (*log)->WriteHeader({"test", "memory", "now"});
    (*log)->WriteConfig(1, "");
    Link link;
    FakeRobotEnd robot_end(*link.robot, AnswerEverything);
    protocol::Connection connection(*link.server, clock);
    connection.SetFrameTap((*log)->Tap());
    (*log)->WriteConnect("memory");
    ASSERT_TRUE(protocol::Handshake(connection, protocol::Hello{}, 2s).ok());
    ProtocolRobot robot(connection);
    ASSERT_TRUE(robot.SetPose({0.8, 0.8, 0.0}).ok());
    live_sweeps.push_back(robot.Sweep({23, 0.26}).value());
    live_move = robot.MoveTo({1.5, 0.8, 0.0});
    ASSERT_TRUE(live_move.ok());
  }
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  Result<ReplayRobot> replay = ReplayRobot::FromLog(*log);
  ASSERT_TRUE(replay.ok()) << replay.error().ToString();
  EXPECT_TRUE(replay->SetPose({0.8, 0.8, 0.0}).ok());
  Result<std::vector<SonarReading>> sweep = replay->Sweep({23, 0.26});
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  EXPECT_EQ(*sweep, live_sweeps[0]);
  Result<ReplayRobot> copy = ReplayRobot::FromLog(*log);
  Result<RobotMoveResult> move = replay->MoveTo({1.5, 0.8, 0.0});
  ASSERT_TRUE(move.ok()) << move.error().ToString();
  EXPECT_EQ(move->outcome, live_move->outcome);
  EXPECT_EQ(move->odom_pose, live_move->odom_pose);
  EXPECT_EQ(replay->RemainingCommands(), 0);
  Result<Pose2> beyond = replay->GetPose();
  ASSERT_FALSE(beyond.ok());
  EXPECT_EQ(beyond.error().code, ErrorCode::kCancelled);

  ASSERT_TRUE(copy.ok());
  Status diverged = copy->SetPose({0.9, 0.8, 0.0});
  ASSERT_FALSE(diverged.ok());
  EXPECT_EQ(diverged.error().code, ErrorCode::kInternal);
  EXPECT_NE(diverged.error().message.find("diverged"), std::string::npos)
      << diverged.error().message;
}

}  // namespace
}  // namespace nxtmap::app

namespace nxtmap::app {
namespace {

// Robot ends over fresh in-memory links, one a connection: on the first `dropping` links
// the robot closes the link when a MOVE_TO arrives (mid-command); the others answer all.
struct DroppingRobots {
  explicit DroppingRobots(std::size_t dropping) : dropping_links(dropping) {}
  RobotLink::Opener Opener() {
    return [this](Duration) -> Result<std::unique_ptr<ByteStream>> {
      links.push_back(std::make_unique<Link>());
      ByteStream* robot_stream = links.back()->robot.get();
      const bool drops = links.size() <= dropping_links;
      ends.push_back(std::make_unique<FakeRobotEnd>(
          *robot_stream, [drops, robot_stream](protocol::Connection& c, const protocol::Message& m) {
            if (drops && std::holds_alternative<protocol::MoveTo>(m)) {
              robot_stream->Close();
              return false;
            }
            return AnswerEverything(c, m);
          }));
      return std::move(links.back()->server);
    };
  }
  std::size_t dropping_links;
  std::vector<std::unique_ptr<Link>> links;
  std::vector<std::unique_ptr<FakeRobotEnd>> ends;  // after links: the ends stop first
};

// The first link drops when the first MOVE_TO arrives; RobotLink opens a second one,
// handshakes and sends the MOVE_TO again, which the second robot end answers.
TEST(RobotLinkTest, ReconnectsAfterADropAndSendsTheCommandAgain) {
  SteadyClock clock;
  auto log = SessionLogWriter::Open(::testing::TempDir() + "/robot_link_test.log", clock);
  ASSERT_TRUE(log.ok());
  DroppingRobots robots(1);
  std::vector<std::string> info;
  RobotLinkOptions options;
  options.connect_timeout = 2s;
  options.reconnect_for = 5s;
  options.robot.move_timeout = 2s;
  Result<std::unique_ptr<RobotLink>> link =
      RobotLink::Connect(robots.Opener(), options, **log, clock, nullptr,
                         [&](const std::string& s) { info.push_back(s); });
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  Result<RobotMoveResult> moved = (*link)->MoveTo({0.3, 0.0, 0.0});
  ASSERT_TRUE(moved.ok()) << moved.error().ToString();
  EXPECT_EQ(moved->outcome, MoveOutcome::kArrived);
  EXPECT_EQ((*link)->reconnects(), 1);
  EXPECT_EQ(robots.links.size(), 2u);
  ASSERT_FALSE(info.empty());
}

TEST(RobotLinkTest, NoReconnectTimeMeansTheLinkIsLostForGood) {
  SteadyClock clock;
  auto log = SessionLogWriter::Open(::testing::TempDir() + "/robot_link_test2.log", clock);
  ASSERT_TRUE(log.ok());
  DroppingRobots robots(std::numeric_limits<std::size_t>::max());
  RobotLinkOptions options;
  options.connect_timeout = 2s;
  options.reconnect_for = Duration::zero();
  options.robot.move_timeout = 2s;
  Result<std::unique_ptr<RobotLink>> link =
      RobotLink::Connect(robots.Opener(), options, **log, clock, nullptr, {});
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  Result<RobotMoveResult> moved = (*link)->MoveTo({0.3, 0.0, 0.0});
  ASSERT_FALSE(moved.ok());
  EXPECT_TRUE(moved.error().code == ErrorCode::kDisconnected ||
              moved.error().code == ErrorCode::kTimeout)
      << moved.error().ToString();
  EXPECT_EQ(robots.links.size(), 1u);
}

}  // namespace
}  // namespace nxtmap::app
