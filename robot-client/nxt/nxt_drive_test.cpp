// NxtDrive against the virtual brick over a pseudo-terminal: the tacho counts and the
// odometry of a 0.3 m travel and a 90 degree turn, a blocked travel, stop, and errors.

#include "robot-client/nxt/nxt_drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot-client/virtual_nxt/virtual_nxt_fixture.h"

namespace nxtmap::nxt {
namespace {

constexpr int kMaxUpdates = 2000;

class NxtDriveTest : public testing::VirtualNxtTest {
 protected:
  std::unique_ptr<NxtDrive> MakeDrive(NxtDriveConfig config = {}) {
    auto drive = NxtDrive::Create(brick(), driver_clock_, config);
    EXPECT_TRUE(drive.ok()) << drive.error().ToString();
    return drive.ok() ? std::move(*drive) : nullptr;
  }
  // Runs the motion to its end as a command loop would, 50 ms of driver time per poll.
  void RunToEnd(NxtDrive& drive) {
    for (int i = 0; i < kMaxUpdates; ++i) {
      auto moving = drive.Update();
      ASSERT_TRUE(moving.ok()) << moving.error().ToString();
      if (!*moving) return;
      driver_clock_.Advance(std::chrono::milliseconds(50));
    }
    FAIL() << "motion did not end";
  }
};

TEST_F(NxtDriveTest, TravelOfThirtyCentimetresGivesExpectedCountsAndOdometry) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.3).ok());
  RunToEnd(*drive);
  // 0.3 m on a 56 mm wheel: 0.3 / (pi * 0.056) * 360 = 613.9 degrees.
  const int expected = 614;
  EXPECT_EQ(drive->left_tacho_count(), expected);
  EXPECT_EQ(drive->right_tacho_count(), expected);
  EXPECT_EQ(virtual_brick().MotorState(kOutputPortB).tacho_count, expected);
  EXPECT_EQ(virtual_brick().MotorState(kOutputPortB).run_state, kRunStateIdle);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(odom->x, 0.3, 0.001);
  EXPECT_NEAR(odom->y, 0.0, 1e-6);
  EXPECT_NEAR(odom->theta, 0.0, 1e-6);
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
  EXPECT_EQ(drive->left_tacho_count(), -193);
  EXPECT_EQ(drive->right_tacho_count(), 193);
  auto odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(RadToDeg(odom->theta), 90.0, 0.5);
  EXPECT_NEAR(odom->x, 0.0, 1e-6);
  EXPECT_NEAR(odom->y, 0.0, 1e-6);
  // The NXT's turns are good to about 5 degrees (seed 2.4).
  EXPECT_NEAR(RadToDeg(virtual_brick().TruePose().theta), 90.0, 5.0);
  // Clockwise back: the counts return to zero and so does the heading.
  ASSERT_TRUE(drive->StartRotate(DegToRad(-90.0)).ok());
  RunToEnd(*drive);
  EXPECT_EQ(drive->left_tacho_count(), 0);
  EXPECT_EQ(drive->right_tacho_count(), 0);
  odom = drive->OdometryPose();
  ASSERT_TRUE(odom.ok());
  EXPECT_NEAR(odom->theta, 0.0, 1e-9);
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
  EXPECT_EQ(left.tacho_limit, 205u);  // 0.1 m: 204.6 degrees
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
  EXPECT_GT(counts, 0);
  EXPECT_LT(counts, 1023);
  // Nothing turns after the stop.
  auto later = drive->OdometryPose();
  ASSERT_TRUE(later.ok());
  ASSERT_TRUE(drive->OdometryPose().ok());
  EXPECT_EQ(drive->left_tacho_count(), counts);
  EXPECT_NEAR(later->x, counts * kPi * 0.056 / 360.0, 1e-9);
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
  EXPECT_NEAR(odom->x, 1.0, 1e-3);
  EXPECT_NEAR(odom->y, 2.2, 1e-3);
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
}

}  // namespace
}  // namespace nxtmap::nxt
