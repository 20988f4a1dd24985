// A continued session's log replays segment by segment (replay_robot.h): the earlier
// session's records until they can answer no more, then the continued session's own link,
// past its alignment SET_POSE, its command numbers starting again.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "server/app/robot/replay_robot.h"
#include "server/app/robot/testing/earlier_session.h"

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;

constexpr testing::EarlierSession kEarlier{};  // its GET_POSE got no reply (the link was lost)
constexpr Pose2 kAnswered{0.1, 0.2, 0.3};      // AnswerEverything's GET_POSE reply

// The wire carries angles coarser than a double.
void ExpectAnswered(const Pose2& p) {
  EXPECT_NEAR(p.x, kAnswered.x, 1e-6);
  EXPECT_NEAR(p.y, kAnswered.y, 1e-6);
  EXPECT_NEAR(p.theta, kAnswered.theta, 1e-3);
}

std::string TempLog(const std::string& name) { return ::testing::TempDir() + "/" + name + ".log"; }

// The continued session's log: the earlier records (kEarlier's, with `earlier_stopped` the
// run's STOP after its lost GET_POSE), the continue record, a new link on which `live` sends
// what the continued session sent its live robot.
template <typename Live>
Result<ReplayRobot> Continued(const std::string& name, bool earlier_stopped, Live live) {
  const std::string earlier_path = TempLog(name + "_earlier");
  const std::string path = TempLog(name);
  const SessionLog earlier = testing::RecordEarlierSession(earlier_path, {.stopped = earlier_stopped});
  SteadyClock clock;
  {
    auto log = SessionLogWriter::Open(path, clock);
    EXPECT_TRUE(log.ok());
    (*log)->WriteHeader({"test", "memory", "now", kContinuedSessionLogVersion});
    (*log)->WriteConfig(1, "");
    ContinueRecord record;
    record.from = earlier_path;
    record.earlier_end = "link-lost";
    record.alignment = kEarlier.target;
    EXPECT_TRUE((*log)->WriteContinuation(earlier_path, earlier, record).ok());
    testing::RecordedLink link(**log, testing::AnswerEverything);
    live(link.robot());
  }
  Result<SessionLog> log = ReadSessionLog(path);
  std::filesystem::remove(earlier_path);
  std::filesystem::remove(path);
  if (!log.ok()) return log.error();
  return ReplayRobot::FromLog(*log);
}

TEST(ReplayRobotContinueTest, TheEarlierRecordsAnswerThenTheContinuedLinkPastItsAlignment) {
  Result<ReplayRobot> replay = Continued("continue_lost", false, [](ProtocolRobot& live) {
    EXPECT_TRUE(live.SetPose(kEarlier.target).ok());  // the alignment
    EXPECT_TRUE(live.GetPose().ok());                 // the request the earlier log never answered
    EXPECT_TRUE(live.MoveTo({0.2, 0.8, 0.0}).ok());
  });
  ASSERT_TRUE(replay.ok()) << replay.error().ToString();
  testing::AskAnsweredRequests(*replay);
  Result<Pose2> pose = replay->GetPose();
  ASSERT_TRUE(pose.ok()) << pose.error().ToString();
  ExpectAnswered(*pose);
  EXPECT_FALSE(replay->AtEnd());
  Result<RobotMoveResult> moved = replay->MoveTo({0.2, 0.8, 0.0});  // number 3 again, a new command
  ASSERT_TRUE(moved.ok()) << moved.error().ToString();
  EXPECT_EQ(moved->odom_pose, (Pose2{0.2, 0.8, 0.0}));
  EXPECT_EQ(replay->RemainingCommands(), 0);
  EXPECT_FALSE(replay->GetPose().ok());
  EXPECT_TRUE(replay->AtEnd());
}

TEST(ReplayRobotContinueTest, TheEarlierSessionsStopIsNoEndOfTheContinuedOne) {
  Result<ReplayRobot> replay = Continued("continue_stopped", true, [](ProtocolRobot& live) {
    EXPECT_TRUE(live.SetPose(kEarlier.target).ok());
    EXPECT_TRUE(live.GetPose().ok());
  });
  ASSERT_TRUE(replay.ok()) << replay.error().ToString();
  testing::AskAnsweredRequests(*replay);
  Result<Pose2> pose = replay->GetPose();
  ASSERT_TRUE(pose.ok()) << pose.error().ToString();
  ExpectAnswered(*pose);
}

// Stopped at the switch: no alignment was sent, only the run's STOP; the replay ends there
// as the continued session did.
TEST(ReplayRobotContinueTest, AContinuedSessionStoppedBeforeItWentLiveEndsStopped) {
  Result<ReplayRobot> replay =
      Continued("continue_stop_at_switch", false, [](ProtocolRobot& live) { EXPECT_TRUE(live.Stop().ok()); });
  ASSERT_TRUE(replay.ok()) << replay.error().ToString();
  testing::AskAnsweredRequests(*replay);
  Result<Pose2> pose = replay->GetPose();
  ASSERT_FALSE(pose.ok());
  EXPECT_EQ(pose.error().code, ErrorCode::kCancelled) << pose.error().ToString();
  EXPECT_NE(pose.error().message.find("stopped here"), std::string::npos) << pose.error().message;
  EXPECT_TRUE(replay->AtEnd());
}

}  // namespace
}  // namespace nxtmap::app
