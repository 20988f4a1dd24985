#include "server/app/robot/replay_robot.h"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/memory_stream.h"
#include "server/app/robot/testing/fake_robot_end.h"
#include "server/app/formats/session_log.h"
#include "server/app/robot/protocol_robot.h"

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;
using testing::AnswerEverything;
using testing::FakeRobotEnd;
using testing::Link;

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
