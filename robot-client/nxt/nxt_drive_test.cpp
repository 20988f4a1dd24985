// NxtDrive against the virtual brick over a pseudo-terminal: the tacho counts and the
// odometry of a 0.3 m travel and a 90 degree turn, a blocked travel, stop, and errors.
// This fixture's driver clock is not the brick's (virtual_nxt_fixture.h), so the drive
// cannot time a brake between polls: it brakes at the nearest poll, its last stretch
// slowed to about 2 degrees a poll, and lands within kLandingToleranceDeg. The landings
// on a clock shared with the brick, at several latencies, are nxt_drive_landing_test.cpp's.

#include "robot-client/nxt/nxt_drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot-client/nxt/nxt_drive_fixture.h"

namespace nxtmap::nxt {
namespace {

constexpr double kLandingToleranceDeg = 2.0;
constexpr double kMetresPerDegree = kPi * 0.056 / 360.0;
// GETOUTPUTSTATE of the right wheel comes a round trip (40 ms here) after the left one's:
// at 360 deg/s the dead reckoning sees the wheels 14 degrees apart, a heading of 3.4
// degrees, while cruising, and the path it integrates strays sideways by up to this.
constexpr double kReadingLagDriftM = 0.015;

using NxtDriveTest = testing::NxtDriveFixture;

TEST_F(NxtDriveTest, TravelOfThirtyCentimetresGivesExpectedCountsAndOdometry) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.3).ok());
  RunToEnd(*drive);
  // 0.3 m on a 56 mm wheel: 0.3 / (pi * 0.056) * 360 = 613.9 degrees.
  const double expected = 613.9;
  EXPECT_NEAR(drive->left_tacho_count(), expected, kLandingToleranceDeg);
  EXPECT_NEAR(drive->right_tacho_count(), expected, kLandingToleranceDeg);
  EXPECT_EQ(virtual_brick().MotorState(kOutputPortB).tacho_count, drive->left_tacho_count());
  // Braked by the drive, not stopped by a limit: power 0, running, no limit.
  EXPECT_EQ(virtual_brick().MotorState(kOutputPortB).run_state, kRunStateRunning);
  EXPECT_EQ(virtual_brick().MotorState(kOutputPortB).power, 0);
  EXPECT_EQ(virtual_brick().MotorState(kOutputPortB).tacho_limit, 0u);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(odom->x, 0.3, kLandingToleranceDeg * kMetresPerDegree);
  // Wheels apart by at most twice the tolerance: 4 x 0.49 mm / 0.12 m = 0.016 rad.
  EXPECT_NEAR(odom->theta, 0.0, 2 * kLandingToleranceDeg * kMetresPerDegree / 0.12);
  EXPECT_NEAR(odom->y, 0.0, kReadingLagDriftM);
  // The body moved by the noisy version: within a few percent (3 sigma: 4.5 %).
  const Pose2 truth = virtual_brick().TruePose();
  EXPECT_NEAR(truth.x, 0.8, 0.3 * 0.05);
  EXPECT_NEAR(truth.y, 0.8, 0.01);
}

TEST_F(NxtDriveTest, NinetyDegreeTurnGivesExpectedCountsAndOdometry) {
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartRotate(DegToRad(90.0)).ok());
  RunToEnd(*drive);
  // Each wheel rolls pi/2 * 0.06 m = 94.2 mm: 192.9 degrees, the left one backwards.
  EXPECT_NEAR(drive->left_tacho_count(), -192.9, kLandingToleranceDeg);
  EXPECT_NEAR(drive->right_tacho_count(), 192.9, kLandingToleranceDeg);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  // 2 degrees on each wheel: 2 x 2 x 0.49 mm / 0.12 m = 0.93 degrees of heading.
  EXPECT_NEAR(RadToDeg(odom->theta), 90.0, 1.0);
  EXPECT_NEAR(odom->x, 0.0, 0.2 * kReadingLagDriftM);
  EXPECT_NEAR(odom->y, 0.0, 0.2 * kReadingLagDriftM);
  // The NXT's turns are good to about 5 degrees (seed 2.4).
  EXPECT_NEAR(RadToDeg(virtual_brick().TruePose().theta), 90.0, 5.0);
  // Clockwise back: each wheel lands on its new target, counted from where it stood.
  ASSERT_TRUE(drive->StartRotate(DegToRad(-90.0)).ok());
  const double left_target = drive->left_target_count();
  const double right_target = drive->right_target_count();
  RunToEnd(*drive);
  EXPECT_NEAR(drive->left_tacho_count(), left_target, kLandingToleranceDeg);
  EXPECT_NEAR(drive->right_tacho_count(), right_target, kLandingToleranceDeg);
  odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(RadToDeg(odom->theta), 0.0, 2.0);
}

TEST_F(NxtDriveTest, MotorsAreDrivenWithNoReplyTelegrams) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.1).ok());
  ASSERT_TRUE(brick().KeepAlive().ok());  // a round trip: the brick has seen the commands
  const OutputState left = virtual_brick().MotorState(kOutputPortB);
  EXPECT_EQ(left.mode, kModeMotorOn | kModeBrake | kModeRegulated);
  EXPECT_EQ(left.regulation_mode, kRegulationMotorSpeed);
  EXPECT_EQ(left.power, 50);
  EXPECT_EQ(left.tacho_limit, 0u);  // run forever: the drive brakes it (docs/nxt.md §1.4)
  EXPECT_EQ(left.run_state, kRunStateRunning);
  EXPECT_EQ(virtual_brick().RequestCount(kSetOutputState), 2);
  RunToEnd(*drive);
}

TEST_F(NxtDriveTest, TravelIntoAWallStallsAndKeepsTheOdometryOfWhatWasDriven) {
  // The wall at x = 1.6 is 0.35 m ahead; the 8 cm body touches it after 0.27 m.
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.6).ok());
  RunToEnd(*drive);
  EXPECT_TRUE(drive->last_motion_stalled());
  EXPECT_TRUE(virtual_brick().in_contact());
  EXPECT_NEAR(virtual_brick().TruePose().x, 1.6 - 0.08, 1e-3);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  // The wheels stalled where the body stopped: the odometry saw the (noisy) 0.27 m.
  EXPECT_NEAR(odom->x, 0.27, 0.27 * 0.05);
  // Braked: power 0, running, no limit.
  const OutputState right = virtual_brick().MotorState(kOutputPortC);
  EXPECT_EQ(right.power, 0);
  EXPECT_EQ(right.tacho_limit, 0u);
}

TEST_F(NxtDriveTest, StopBrakesBothMotorsAndKeepsTheOdometry) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.5).ok());
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(drive->Update().ok());
  ASSERT_TRUE(drive->Stop().ok());
  auto moving = drive->Update();
  ASSERT_TRUE(moving.ok());
  EXPECT_FALSE(*moving);
  const std::int32_t counts = drive->left_tacho_count();
  const std::int32_t right_counts = drive->right_tacho_count();
  EXPECT_GT(counts, 0);
  EXPECT_LT(counts, 1023);
  // Nothing turns after the stop.
  auto later = drive->OdometryPose();
  ASSERT_TRUE(later.ok());
  ASSERT_TRUE(drive->OdometryPose().ok());
  EXPECT_EQ(drive->left_tacho_count(), counts);
  EXPECT_EQ(drive->right_tacho_count(), right_counts);
  EXPECT_NEAR(later->x, 0.5 * (counts + right_counts) * kMetresPerDegree, 1e-3);
  for (std::uint8_t port : {kOutputPortB, kOutputPortC}) {
    EXPECT_EQ(virtual_brick().MotorState(port).power, 0);
    EXPECT_EQ(virtual_brick().MotorState(port).tacho_limit, 0u);
  }
}

TEST_F(NxtDriveTest, MovesCutShortLeaveNothingBehind) {
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  // A travel stopped half-way, then a turn that a travel pre-empts: on the firmware's
  // cumulative goal the next limited moves would run wrong (tacho_limit_moves_test.cpp).
  // The driver's clock runs at a steady pace throughout, as the drive's timing assumes.
  const auto step = [&](int updates) {
    for (int i = 0; i < updates; ++i) {
      ASSERT_TRUE(drive->Update().ok());
      driver_clock_.Advance(std::chrono::milliseconds(50));
    }
  };
  ASSERT_TRUE(drive->StartTravel(0.3).ok());
  step(8);
  ASSERT_TRUE(drive->Stop().ok());
  ASSERT_TRUE(drive->StartRotate(DegToRad(90.0)).ok());
  step(5);
  ASSERT_TRUE(drive->moving());
  for (const double travel_m : {0.2, -0.1}) {
    ASSERT_TRUE(drive->StartTravel(travel_m).ok());
    RunToEnd(*drive);
    ASSERT_TRUE(drive->OdometryPose().ok());
    EXPECT_NEAR(drive->left_tacho_count(), drive->left_target_count(), kLandingToleranceDeg);
    EXPECT_NEAR(drive->right_tacho_count(), drive->right_target_count(), kLandingToleranceDeg);
  }
  ASSERT_TRUE(drive->StartRotate(DegToRad(-45.0)).ok());
  RunToEnd(*drive);
  ASSERT_TRUE(drive->OdometryPose().ok());
  EXPECT_NEAR(drive->left_tacho_count(), drive->left_target_count(), kLandingToleranceDeg);
  EXPECT_NEAR(drive->right_tacho_count(), drive->right_target_count(), kLandingToleranceDeg);
}

TEST_F(NxtDriveTest, SetOdometryPoseContinuesFromTheNewPose) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->SetOdometryPose(MakePose(1.0, 2.0, kPi / 2)).ok());
  ASSERT_TRUE(drive->StartTravel(0.2).ok());
  RunToEnd(*drive);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(odom->x, 1.0, kReadingLagDriftM);  // sideways of the new heading
  EXPECT_NEAR(odom->y, 2.2, kLandingToleranceDeg * kMetresPerDegree);
}

TEST_F(NxtDriveTest, ReversedMotorsAndOtherPorts) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"), {}, [] {
    VirtualBrickOptions o;
    o.left_port = kOutputPortA;
    o.right_port = kOutputPortC;
    return o;
  }());
  NxtDriveConfig config;
  config.left_port = kOutputPortA;
  config.right_port = kOutputPortC;
  config.reversed = true;
  auto drive = MakeDrive(config);
  ASSERT_NE(drive, nullptr);
  // Reversed motors: a forward travel turns the motors backwards; the body goes back.
  ASSERT_TRUE(drive->StartTravel(0.1).ok());
  RunToEnd(*drive);
  EXPECT_EQ(drive->left_tacho_count(), -205);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(odom->x, 0.1, 1e-3);
  EXPECT_LT(virtual_brick().TruePose().x, 0.45);
}

TEST_F(NxtDriveTest, ErrorStatusFromTheBrickIsAClearError) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.1).ok());
  virtual_brick().InjectStatus(kGetOutputState, kStatusBadInputOutput);
  auto moving = drive->Update();
  ASSERT_FALSE(moving.ok());
  EXPECT_EQ(moving.error().code, ErrorCode::kDevice);
  EXPECT_EQ(moving.error().message,
            "NXT GETOUTPUTSTATE failed: bad input or output specified (status 0xF0)");
}

TEST_F(NxtDriveTest, BadConfigIsRefused) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  NxtDriveConfig config;
  config.right_port = config.left_port;
  auto drive = NxtDrive::Create(brick(), driver_clock_, config);
  ASSERT_FALSE(drive.ok());
  EXPECT_EQ(drive.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(drive.error().message, "NXT drive config: left_port and right_port must differ");
  config = {};
  config.wheel_diameter_m = 0.0;
  EXPECT_EQ(ValidateNxtDriveConfig(config).error().message, "wheel_diameter_m must be > 0");
  config = {};
  config.approach_power = 0;
  EXPECT_EQ(ValidateNxtDriveConfig(config).error().message, "approach_power must be in [1, 100]");
}

}  // namespace
}  // namespace nxtmap::nxt
