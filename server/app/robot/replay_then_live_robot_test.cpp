#include "server/app/robot/replay_then_live_robot.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/app/robot/log_end_pose.h"
#include "server/app/robot/testing/earlier_session.h"

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;

// The live robot: it notes every request and answers at once (refusing the first
// `refused_set_poses` SET_POSEs).
class NotingRobot final : public Robot {
 public:
  Result<RobotMoveResult> MoveTo(const Pose2& target) override {
    requests.push_back("MoveTo");
    return RobotMoveResult{MoveOutcome::kArrived, target};
  }
  Result<Pose2> GetPose() override {
    requests.push_back("GetPose");
    return pose;
  }
  Status SetPose(const Pose2& p) override {
    requests.push_back("SetPose");
    if (refused_set_poses > 0) {
      --refused_set_poses;
      return MakeError(ErrorCode::kDevice, "refused");
    }
    set_poses.push_back(p);
    pose = p;
    return Status::Ok();
  }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec&) override {
    requests.push_back("Sweep");
    return std::vector<SonarReading>{};
  }
  std::vector<std::string> requests;
  std::vector<Pose2> set_poses;  // the ones it took
  int refused_set_poses = 0;      // refused before it takes one
  Pose2 pose;
};

// The earlier sessions (testing::EarlierSession): kEarlier's last GET_POSE got no reply;
// kAnswered's log ends after the move.
constexpr testing::EarlierSession kEarlier{};
constexpr testing::EarlierSession kAnswered{.lost_at_get_pose = false};

TEST(ReplayThenLiveRobotTest, TheLogAnswersUntilItEndsThenTheLiveRobotIsAlignedAndAsked) {
  const SessionLog log = testing::EarlierSessionLog("replay_then_live_ends", kAnswered);
  Result<ReplayRobot> replay = ReplayRobot::FromLog(log);
  ASSERT_TRUE(replay.ok()) << replay.error().ToString();
  const LogEndPose end = FindLogEndPose(replay->events(), log.sweeps);
  ASSERT_TRUE(end.odometry.has_value());
  EXPECT_EQ(*end.odometry, kEarlier.target);  // the move's result: the last pose the log reported
  NotingRobot live;
  int switches = 0;
  int replayed = 0;
  ReplayThenLiveRobot robot(*replay, live, end.odometry, nullptr,
                            {[&] { ++replayed; }, [&] { ++switches; }});

  ASSERT_TRUE(robot.SetPose(kEarlier.start).ok());
  ASSERT_TRUE(robot.Sweep({6, 0.26}).ok());
  Result<RobotMoveResult> moved = robot.MoveTo(kEarlier.target);
  ASSERT_TRUE(moved.ok()) << moved.error().ToString();
  EXPECT_TRUE(live.requests.empty());
  EXPECT_FALSE(robot.live());
  EXPECT_EQ(replayed, 3);

  // The log has no fourth command: the live robot learns the log's odometry, then is asked.
  live.pose = {9.0, 9.0, 0.0};  // a robot client started afresh would say (0, 0, 0)
  Result<Pose2> pose = robot.GetPose();
  ASSERT_TRUE(pose.ok()) << pose.error().ToString();
  EXPECT_EQ(*pose, kEarlier.target);
  EXPECT_EQ(live.requests, (std::vector<std::string>{"SetPose", "GetPose"}));
  EXPECT_EQ(live.set_poses, std::vector<Pose2>{kEarlier.target});
  EXPECT_TRUE(robot.live());
  EXPECT_EQ(switches, 1);

  // From then on every request goes to the live robot, with no second alignment.
  ASSERT_TRUE(robot.MoveTo({0.2, 0.8, 0.0}).ok());
  EXPECT_EQ(live.requests, (std::vector<std::string>{"SetPose", "GetPose", "MoveTo"}));
  EXPECT_EQ(switches, 1);
  EXPECT_EQ(replayed, 4);  // the request that met the log's end was tried there first
}

TEST(ReplayThenLiveRobotTest, ACommandTheLogNeverAnsweredGoesToTheLiveRobot) {
  const SessionLog log = testing::EarlierSessionLog("replay_then_live_lost");
  Result<ReplayRobot> replay = ReplayRobot::FromLog(log);
  ASSERT_TRUE(replay.ok());
  NotingRobot live;
  ReplayThenLiveRobot robot(*replay, live, kEarlier.target, nullptr, {});
  testing::AskAnsweredRequests(robot);
  ASSERT_TRUE(robot.GetPose().ok());  // the logged GET_POSE has no reply
  EXPECT_TRUE(replay->AtEnd());
  EXPECT_EQ(live.requests, (std::vector<std::string>{"SetPose", "GetPose"}));
}

TEST(ReplayThenLiveRobotTest, AStopWaitsForTheLogsEndThenNothingIsSentUntilTheAlignment) {
  const SessionLog log = testing::EarlierSessionLog("replay_then_live_stop", kAnswered);
  Result<ReplayRobot> replay = ReplayRobot::FromLog(log);
  ASSERT_TRUE(replay.ok());
  NotingRobot live;
  std::atomic<bool> stop{true};
  int switches = 0;
  ReplayThenLiveRobot robot(*replay, live, kEarlier.target, &stop, {{}, [&] { ++switches; }});
  testing::AskAnsweredRequests(robot);  // replayed, stop or not
  Result<Pose2> pose = robot.GetPose();
  ASSERT_FALSE(pose.ok());
  EXPECT_EQ(pose.error().code, ErrorCode::kCancelled);
  EXPECT_EQ(switches, 1);
  EXPECT_TRUE(live.requests.empty());
  EXPECT_FALSE(robot.live());
  // The stop cleared: the alignment it kept from the live robot goes first.
  stop = false;
  EXPECT_TRUE(robot.Sweep({6, 0.26}).ok());
  EXPECT_EQ(live.requests, (std::vector<std::string>{"SetPose", "Sweep"}));
  EXPECT_EQ(live.set_poses, std::vector<Pose2>{kEarlier.target});
  EXPECT_TRUE(robot.live());
  EXPECT_EQ(switches, 1);
  stop = true;
  EXPECT_FALSE(robot.Sweep({6, 0.26}).ok());
  EXPECT_EQ(live.requests, (std::vector<std::string>{"SetPose", "Sweep"}));
}

TEST(ReplayThenLiveRobotTest, AFailedAlignmentIsSentAgainBeforeTheNextRequest) {
  const SessionLog log = testing::EarlierSessionLog("replay_then_live_refused", kAnswered);
  Result<ReplayRobot> replay = ReplayRobot::FromLog(log);
  ASSERT_TRUE(replay.ok());
  NotingRobot live;
  live.refused_set_poses = 1;
  ReplayThenLiveRobot robot(*replay, live, kEarlier.target, nullptr, {});
  testing::AskAnsweredRequests(robot);
  const Result<Pose2> refused = robot.GetPose();
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kDevice);
  EXPECT_FALSE(robot.live());
  EXPECT_EQ(live.requests, std::vector<std::string>{"SetPose"});
  ASSERT_TRUE(robot.GetPose().ok());
  EXPECT_EQ(live.requests, (std::vector<std::string>{"SetPose", "SetPose", "GetPose"}));
  EXPECT_TRUE(robot.live());
}

TEST(ReplayThenLiveRobotTest, ADivergenceIsAnErrorNotTheLogsEnd) {
  const SessionLog log = testing::EarlierSessionLog("replay_then_live_diverged", kAnswered);
  Result<ReplayRobot> replay = ReplayRobot::FromLog(log);
  ASSERT_TRUE(replay.ok());
  NotingRobot live;
  ReplayThenLiveRobot robot(*replay, live, kEarlier.target, nullptr, {});
  const Status s = robot.SetPose({0.1, 0.1, 0.0});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInternal) << s.error().ToString();
  EXPECT_FALSE(robot.live());
  EXPECT_TRUE(live.requests.empty());
}

}  // namespace
}  // namespace nxtmap::app
