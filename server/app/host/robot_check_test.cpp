#include "server/app/host/robot_check.h"

#include <gtest/gtest.h>

namespace nxtmap::host {
namespace {

// A robot whose odometry follows every move exactly and whose sonar reads `range`.
class ObedientRobot final : public Robot {
 public:
  std::optional<double> range = 0.42;
  Pose2 pose{1.0, 2.0, 0.5};
  std::vector<Pose2> targets;

  Result<RobotMoveResult> MoveTo(const Pose2& target) override {
    targets.push_back(target);
    pose = target;
    return RobotMoveResult{MoveOutcome::kArrived, pose};
  }
  Result<Pose2> GetPose() override { return pose; }
  Status SetPose(const Pose2& p) override {
    pose = p;
    return Status::Ok();
  }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override {
    EXPECT_EQ(spec.count, 1);
    return std::vector<SonarReading>{{0.0, range, pose}};
  }
};

TEST(RobotCheckTest, PingTheSonarReadsOnceAndSaysWhat) {
  ObedientRobot robot;
  const Result<CheckResult> r = RunRobotCheck(robot, RobotCheck::kPingSonar);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->text, "ping the sonar: 0.420 m");
  EXPECT_EQ(r->range_m, 0.42);
  robot.range.reset();
  EXPECT_EQ(RunRobotCheck(robot, RobotCheck::kPingSonar)->text, "ping the sonar: no echo");
}

TEST(RobotCheckTest, TurnAndDriveAreRelativeToWhereTheRobotIs) {
  ObedientRobot robot;
  const Result<CheckResult> turned = RunRobotCheck(robot, RobotCheck::kTurn90);
  ASSERT_TRUE(turned.ok());
  EXPECT_NEAR(robot.targets.back().x, 1.0, 1e-12);
  EXPECT_NEAR(robot.targets.back().theta, 0.5 + kCheckTurnRad, 1e-12);
  EXPECT_EQ(turned->text, "turn 90 degrees: arrived; moved 0.000 m, turned 90.0 degrees by odometry");
  const Result<CheckResult> driven = RunRobotCheck(robot, RobotCheck::kDrive10cm);
  ASSERT_TRUE(driven.ok());
  const double heading = 0.5 + kCheckTurnRad;
  EXPECT_NEAR(robot.targets.back().x, 1.0 + 0.1 * std::cos(heading), 1e-12);
  EXPECT_NEAR(robot.targets.back().y, 2.0 + 0.1 * std::sin(heading), 1e-12);
  EXPECT_EQ(driven->text, "drive 0.1 m: arrived; moved 0.100 m, turned 0.0 degrees by odometry");
}

}  // namespace
}  // namespace nxtmap::host
