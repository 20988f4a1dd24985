#include "server/app/host/stop_at_once.h"

#include <gtest/gtest.h>

namespace nxtmap::host {
namespace {

// Every request ends as the link's wait does when a stop cuts it short.
class CancelledRobot final : public Robot {
 public:
  Result<RobotMoveResult> MoveTo(const Pose2&) override { return Cut(); }
  Result<Pose2> GetPose() override { return Pose2{}; }
  Status SetPose(const Pose2&) override { return Cut(); }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec&) override { return Cut(); }

 private:
  static Error Cut() { return MakeError(ErrorCode::kCancelled, "stopped on request while waiting for a reply"); }
};

TEST(StopAtOnceTest, AnEmergencyStopsTheRobotAsSoonAsTheRequestIsCutShort) {
  CancelledRobot inner;
  std::atomic<bool> emergency{false};
  int stops = 0;
  StopAtOnce robot(inner, emergency, [&] { ++stops; });
  EXPECT_TRUE(robot.GetPose().ok());
  EXPECT_FALSE(robot.MoveTo({}).ok());
  EXPECT_EQ(stops, 0);  // a plain Stop (no emergency) ends after the command, as asked
  emergency.store(true);
  const Result<RobotMoveResult> cut = robot.MoveTo({});
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().code, ErrorCode::kCancelled);  // passed on unchanged
  EXPECT_EQ(stops, 1);
  EXPECT_FALSE(robot.Sweep({}).ok());
  EXPECT_EQ(stops, 1);  // once
  EXPECT_TRUE(robot.stopped());
}

}  // namespace
}  // namespace nxtmap::host
