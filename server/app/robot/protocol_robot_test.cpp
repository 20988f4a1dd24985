#include "server/app/robot/protocol_robot.h"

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

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;
using testing::AnswerEverything;
using testing::FakeRobotEnd;
using testing::Link;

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
  FakeRobotEnd robot_end(*link.robot, [](protocol::Connection& c, const protocol::Message& m) {
    (void)testing::Answer(c, m,
                          protocol::ErrorMessage{protocol::ErrorKind::kHardware, "motor B stalled"});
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

}  // namespace
}  // namespace nxtmap::app
