// NxtDrive's wheel rotation counts (WheelRotationCounts, the robot's TACHO_REPORT) against
// the virtual brick: they are the motors' RotationCount, follow the wheels across moves,
// are not reset by RESETMOTORPOSITION relative=true (BlockTachoCount's reset), and are
// turned round for reversed motors.

#include "robot-client/nxt/nxt_drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot-client/hardware/wheel_degrees.h"
#include "robot-client/nxt/nxt_drive_fixture.h"

namespace nxtmap::nxt {
namespace {

constexpr double kLandingToleranceDeg = 2.0;
// The fixture's 56 mm wheels, 0.12 m apart.
constexpr double kWheelDiameterM = 0.056;
constexpr double kTrackWidthM = 0.12;
const double kTenCentimetresDeg = robot::WheelDegreesForDistance(0.1, kWheelDiameterM);  // 204.6

using NxtDriveCountsTest = testing::NxtDriveFixture;

TEST_F(NxtDriveCountsTest, TheCountsAreTheMotorsRotationCountsAcrossMoves) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  auto drive = MakeDrive();
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.1).ok());
  RunToEnd(*drive);
  auto first = drive->WheelRotationCounts();
  ASSERT_TRUE(first.ok()) << first.error().ToString();
  EXPECT_NEAR(first->left_deg, kTenCentimetresDeg, kLandingToleranceDeg);
  EXPECT_NEAR(first->right_deg, kTenCentimetresDeg, kLandingToleranceDeg);
  EXPECT_EQ(first->left_deg, virtual_brick().MotorState(kOutputPortB).rotation_count);
  EXPECT_EQ(first->right_deg, virtual_brick().MotorState(kOutputPortC).rotation_count);

  // BlockTachoCount's reset leaves them alone; the next move adds to them.
  ASSERT_TRUE(brick().ResetMotorPosition(kOutputPortB, true, ReplyMode::kWanted).ok());
  ASSERT_TRUE(drive->StartTravel(0.1).ok());
  RunToEnd(*drive);
  auto second = drive->WheelRotationCounts();
  ASSERT_TRUE(second.ok());
  EXPECT_NEAR(second->left_deg, 2 * kTenCentimetresDeg, 2 * kLandingToleranceDeg);
  EXPECT_NEAR(second->right_deg, 2 * kTenCentimetresDeg, 2 * kLandingToleranceDeg);
  EXPECT_EQ(second->left_deg, virtual_brick().MotorState(kOutputPortB).rotation_count);

  // A turn in place counts the wheels opposite ways.
  ASSERT_TRUE(drive->StartRotate(kPi / 2).ok());
  RunToEnd(*drive);
  auto turned = drive->WheelRotationCounts();
  ASSERT_TRUE(turned.ok());
  const double turn_deg = robot::WheelDegreesForTurn(kPi / 2, kTrackWidthM, kWheelDiameterM);  // 192.9
  EXPECT_NEAR(turned->left_deg - second->left_deg, -turn_deg, kLandingToleranceDeg);
  EXPECT_NEAR(turned->right_deg - second->right_deg, turn_deg, kLandingToleranceDeg);
}

TEST_F(NxtDriveCountsTest, ReversedMotorsCountForwardsForAForwardTravel) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  NxtDriveConfig config;
  config.reversed = true;
  auto drive = MakeDrive(config);
  ASSERT_NE(drive, nullptr);
  ASSERT_TRUE(drive->StartTravel(0.1).ok());
  RunToEnd(*drive);
  auto counts = drive->WheelRotationCounts();
  ASSERT_TRUE(counts.ok());
  EXPECT_NEAR(counts->left_deg, kTenCentimetresDeg, kLandingToleranceDeg);
  EXPECT_NEAR(counts->right_deg, kTenCentimetresDeg, kLandingToleranceDeg);
  EXPECT_EQ(counts->left_deg, -virtual_brick().MotorState(kOutputPortB).rotation_count);
  EXPECT_EQ(counts->right_deg, -virtual_brick().MotorState(kOutputPortC).rotation_count);
}

}  // namespace
}  // namespace nxtmap::nxt
