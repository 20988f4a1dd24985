#include "robot-client/virtual_nxt/virtual_motor.h"

#include <gtest/gtest.h>

#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

SetOutputStateRequest RunCommand(std::int8_t power, std::uint32_t limit) {
  return {0, power, kModeMotorOn | kModeBrake | kModeRegulated, kRegulationMotorSpeed, 0,
          kRunStateRunning, limit};
}

TEST(VirtualMotorTest, TurnsAtASpeedProportionalToPowerUntilTheLimit) {
  VirtualMotor motor({.max_speed_deg_per_s = 720.0});
  motor.Apply(RunCommand(50, 120));
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(0.1), 36.0);  // 360 deg/s
  for (int i = 0; i < 3; ++i) motor.Advance(motor.PlannedDegrees(0.1));
  EXPECT_TRUE(motor.turning());
  EXPECT_NEAR(motor.PlannedDegrees(0.1), 12.0, 1e-9);  // stops at the limit
  motor.Advance(motor.PlannedDegrees(0.1));
  const OutputState s = motor.State(0);
  EXPECT_FALSE(motor.turning());
  EXPECT_EQ(s.run_state, kRunStateIdle);
  EXPECT_EQ(s.power, 0);
  EXPECT_EQ(s.tacho_count, 120);
}

TEST(VirtualMotorTest, LimitCountsFromTheCommandAndNegativePowerCountsDown) {
  VirtualMotor motor;
  motor.Apply(RunCommand(100, 90));
  motor.Advance(motor.PlannedDegrees(1.0));
  motor.Apply(RunCommand(-100, 90));
  motor.Advance(motor.PlannedDegrees(1.0));
  EXPECT_EQ(motor.State(0).tacho_count, 0);
  EXPECT_EQ(motor.State(0).run_state, kRunStateIdle);
}

TEST(VirtualMotorTest, CoastIdleAndZeroPowerDoNotTurnAndPowerIsClamped) {
  VirtualMotor motor;
  auto coast = RunCommand(80, 0);
  coast.mode = kModeCoast;
  motor.Apply(coast);
  EXPECT_FALSE(motor.turning());
  motor.Apply(RunCommand(0, 0));
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(1.0), 0.0);
  motor.Apply(RunCommand(127, 0));
  EXPECT_EQ(motor.State(0).power, 100);
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(0.5), 360.0);  // no limit: runs on
}

TEST(VirtualMotorTest, ResetsTouchOnlyTheirCounter) {
  VirtualMotor motor;
  motor.Apply(RunCommand(100, 0));
  motor.Advance(200.0);
  motor.ResetPosition(true);
  motor.Advance(10.0);
  motor.ResetPosition(false);
  motor.Advance(5.0);
  const OutputState s = motor.State(1);
  EXPECT_EQ(s.port, 1);
  EXPECT_EQ(s.tacho_count, 215);
  EXPECT_EQ(s.block_tacho_count, 15);
  EXPECT_EQ(s.rotation_count, 5);
}

}  // namespace
}  // namespace nxtmap::nxt
