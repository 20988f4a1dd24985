// VirtualMotor is as strict as the firmware (docs/nxt.md §1.4): cumulative tacho-limit goals,
// coasting past the limit, braking within a degree or two, the IOMap echoed.

#include "robot-client/virtual_nxt/virtual_motor.h"

#include <gtest/gtest.h>

#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

constexpr double kStepS = 0.005;  // the virtual brick's world step
constexpr std::uint8_t kDriveMode = kModeMotorOn | kModeBrake | kModeRegulated;

SetOutputStateRequest RunCommand(std::int8_t power, std::uint32_t limit) {
  return {0, power, kDriveMode, kRegulationMotorSpeed, 0, kRunStateRunning, limit};
}
// nxt-python's brake: power 0, motor on, brake, regulated, running, no limit.
SetOutputStateRequest BrakeCommand() { return RunCommand(0, 0); }

// Steps the motor as the brick does for `seconds`, unblocked.
void RunFor(VirtualMotor& motor, double seconds) {
  for (double t = 0.0; t < seconds - 1e-12; t += kStepS) {
    motor.Advance(motor.PlannedDegrees(kStepS));
  }
}
// Steps until the wheel rests; returns the seconds that took.
double RunToRest(VirtualMotor& motor) {
  double t = 0.0;
  while (motor.turning() && t < 10.0) {
    motor.Advance(motor.PlannedDegrees(kStepS));
    t += kStepS;
  }
  return t;
}
double Position(const VirtualMotor& motor) { return motor.State(0).tacho_count; }

TEST(VirtualMotorTest, TurnsAtASpeedProportionalToPower) {
  VirtualMotor motor({.max_speed_deg_per_s = 720.0});
  motor.Apply(RunCommand(50, 0));
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(0.1), 36.0);  // 360 deg/s
  motor.Apply(RunCommand(127, 0));
  EXPECT_EQ(motor.State(0).power, 100);  // clamped
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(0.5), 360.0);  // no limit: runs on
}

TEST(VirtualMotorTest, AtTheLimitItGoesIdleAndCoastsPastItDespiteBrake) {
  VirtualMotor motor;
  motor.Apply(RunCommand(50, 120));  // 360 deg/s, BRAKE set
  RunFor(motor, 0.35);  // the limit after 0.333 s
  EXPECT_EQ(motor.State(0).run_state, kRunStateIdle);
  EXPECT_TRUE(motor.turning());  // still rolling
  RunToRest(motor);
  // Coasting from 360 deg/s with tau = 0.1 s rolls on 36 degrees.
  EXPECT_NEAR(Position(motor), 120.0 + 360.0 * kCoastTimeConstantS, 1.0);
  EXPECT_FALSE(motor.turning());
}

TEST(VirtualMotorTest, ABrakeStopsTheWheelWithinTwoDegreesAndFiveMilliseconds) {
  VirtualMotor motor;
  motor.Apply(RunCommand(100, 0));
  RunFor(motor, 0.5);
  const double before = Position(motor);
  motor.Apply(BrakeCommand());
  EXPECT_LE(RunToRest(motor), kBrakeStopTimeS + 1e-9);
  EXPECT_NEAR(Position(motor) - before, 0.5 * 720.0 * kBrakeStopTimeS, 1.0);  // 1.8 degrees
  EXPECT_EQ(motor.State(0).run_state, kRunStateRunning);
  // Braked it stays.
  const double stopped = Position(motor);
  RunFor(motor, 1.0);
  EXPECT_EQ(Position(motor), stopped);
}

TEST(VirtualMotorTest, ACoastCommandRollsOnAndABlockedBodyStallsTheWheel) {
  VirtualMotor motor;
  motor.Apply(RunCommand(50, 0));
  RunFor(motor, 0.2);
  auto coast = RunCommand(50, 0);
  coast.mode = kModeCoast;
  motor.Apply(coast);
  EXPECT_EQ(motor.State(0).run_state, kRunStateIdle);
  RunFor(motor, 0.05);
  const double rolling = motor.speed_deg_per_s();
  EXPECT_GT(rolling, 100.0);
  // The body is blocked: it let the wheel turn none of the planned degrees.
  motor.PlannedDegrees(kStepS);
  motor.Advance(0.0);
  EXPECT_FALSE(motor.turning());
  // A powered wheel that is blocked keeps trying and turns as far as it is let.
  motor.Apply(RunCommand(50, 0));
  const double planned = motor.PlannedDegrees(kStepS);
  motor.Advance(0.25 * planned);
  EXPECT_TRUE(motor.turning());
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(kStepS), planned);
}

TEST(VirtualMotorTest, ABrakeCuttingAMoveShortCarriesTheRestIntoTheNextLimit) {
  // A 193-degree turn on both wheels, braked half-way; then a 614-degree travel. The old
  // goals (-193, +193) are still there: the next limits are added to them.
  VirtualMotor left, right;
  left.Apply(RunCommand(-30, 193));
  right.Apply(RunCommand(30, 193));
  RunFor(left, 0.4);
  RunFor(right, 0.4);  // 216 deg/s x 0.4 s = 86 degrees
  left.Apply(BrakeCommand());
  right.Apply(BrakeCommand());
  RunToRest(left);
  RunToRest(right);
  const double left_start = Position(left), right_start = Position(right);
  EXPECT_NEAR(left_start, -86.0, 1.0);
  EXPECT_DOUBLE_EQ(left.goal_deg(), -193.0);
  left.Apply(RunCommand(50, 614));
  right.Apply(RunCommand(50, 614));
  RunFor(left, 3.0);
  RunFor(right, 3.0);
  // The goals were -193 + 614 = 421 and 193 + 614 = 807: the left wheel ran short, the
  // right one too far (each plus its 36-degree coast).
  EXPECT_DOUBLE_EQ(left.goal_deg(), 421.0);
  EXPECT_DOUBLE_EQ(right.goal_deg(), 807.0);
  EXPECT_NEAR(Position(left) - left_start, 421.0 + 36.0 - left_start, 1.0);
  EXPECT_NEAR(Position(right) - right_start, 807.0 + 36.0 - right_start, 1.0);
  EXPECT_LT(Position(left) - left_start, 614.0 - 50.0);
  EXPECT_GT(Position(right) - right_start, 614.0 + 50.0);
}

TEST(VirtualMotorTest, APreemptingLimitedCommandAddsToTheOldGoal) {
  VirtualMotor motor;
  motor.Apply(RunCommand(50, 300));
  RunFor(motor, 0.25);  // 90 degrees
  motor.Apply(RunCommand(50, 100));
  EXPECT_DOUBLE_EQ(motor.goal_deg(), 400.0);  // not 90 + 100
  RunToRest(motor);
  EXPECT_NEAR(Position(motor), 400.0 + 36.0, 1.0);
}

TEST(VirtualMotorTest, TheOvershootOfACoastIsTakenOffTheNextLimit) {
  VirtualMotor motor;
  motor.Apply(RunCommand(100, 90));
  RunToRest(motor);  // coasts 72 degrees past 90
  EXPECT_NEAR(Position(motor), 90.0 + 72.0, 1.0);
  motor.Apply(RunCommand(-100, 90));  // goal 0: runs 162 degrees back, not 90
  RunToRest(motor);
  EXPECT_NEAR(Position(motor), -72.0, 1.0);
}

TEST(VirtualMotorTest, RunningForeverDragsTheGoalAlongAndABrakeLeavesIt) {
  VirtualMotor motor;
  motor.Apply(RunCommand(50, 300));
  RunFor(motor, 0.25);  // 90 of 300 degrees
  motor.Apply(RunCommand(50, 0));
  RunFor(motor, 0.5);  // to 270: the goal follows the wheel
  EXPECT_NEAR(motor.goal_deg(), 270.0, 1e-6);
  motor.Apply(BrakeCommand());
  RunToRest(motor);
  EXPECT_NEAR(motor.goal_deg(), 270.0, 1e-6);  // power 0 does not drag it
  motor.Apply(RunCommand(50, 90));
  RunToRest(motor);
  EXPECT_NEAR(Position(motor), 270.0 + 90.0 + 36.0, 1.0);
}

TEST(VirtualMotorTest, GetOutputStateEchoesTheIoMap) {
  VirtualMotor motor;
  SetOutputStateRequest command = RunCommand(-40, 200);
  command.turn_ratio = 5;
  motor.Apply(command);
  OutputState s = motor.State(2);
  EXPECT_EQ(s.port, 2);
  EXPECT_EQ(s.power, -40);
  EXPECT_EQ(s.mode, kDriveMode);
  EXPECT_EQ(s.regulation_mode, kRegulationMotorSpeed);
  EXPECT_EQ(s.turn_ratio, 5);
  EXPECT_EQ(s.run_state, kRunStateRunning);
  EXPECT_EQ(s.tacho_limit, 200u);
  RunToRest(motor);
  // Past the limit: IDLE, but the power, mode and limit are still what was commanded.
  s = motor.State(2);
  EXPECT_EQ(s.run_state, kRunStateIdle);
  EXPECT_EQ(s.power, -40);
  EXPECT_EQ(s.mode, kDriveMode);
  EXPECT_EQ(s.tacho_limit, 200u);
  EXPECT_NEAR(s.tacho_count, -200 - 288.0 * kCoastTimeConstantS, 1.0);
  EXPECT_EQ(s.block_tacho_count, s.tacho_count);
  EXPECT_EQ(s.rotation_count, s.tacho_count);
}

TEST(VirtualMotorTest, ResetsTouchOnlyTheirCounterAndNotTheGoal) {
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
  EXPECT_DOUBLE_EQ(motor.goal_deg(), 215.0);
}

TEST(VirtualMotorTest, IdleAndZeroPowerDoNotDriveTheWheel) {
  VirtualMotor motor;
  auto idle = RunCommand(80, 0);
  idle.run_state = kRunStateIdle;
  motor.Apply(idle);
  EXPECT_FALSE(motor.turning());
  motor.Apply(RunCommand(0, 0));
  EXPECT_DOUBLE_EQ(motor.PlannedDegrees(1.0), 0.0);
}

}  // namespace
}  // namespace nxtmap::nxt
