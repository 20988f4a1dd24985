#include "robot-client/app/move_executor.h"

#include <gtest/gtest.h>

#include "common/angle.h"
#include "robot-client/app/fake_hardware.h"

namespace nxtmap::robot {
namespace {

using testing::FakeDrive;
using testing::FakeRoomSonar;

// Steps the move to its end (bounded, so a move that never ends fails the test).
protocol::MoveResult RunMove(MoveExecutor& move) {
  for (int i = 0; i < 100000 && move.active(); ++i) {
    Result<bool> moving = move.Step();
    EXPECT_TRUE(moving.ok());
    if (!moving.ok()) break;
  }
  EXPECT_FALSE(move.active());
  EXPECT_TRUE(move.result().has_value());
  return move.result().value_or(protocol::MoveResult{});
}

TEST(TurnToFaceTest, FacesTheTargetOrStaysWhenAlreadyThere) {
  EXPECT_NEAR(TurnToFace({0, 0, 0}, {0, 1, 0}, 0.002), kPi / 2, 1e-12);
  EXPECT_NEAR(TurnToFace({0, 0, kPi / 2}, {1, 0, 0}, 0.002), -kPi / 2, 1e-12);
  EXPECT_NEAR(TurnToFace({1, 1, 3.0}, {0, 1, 0}, 0.002), kPi - 3.0, 1e-12);
  EXPECT_EQ(TurnToFace({1, 1, 0.3}, {1.001, 1, 0}, 0.002), 0.0);
}

TEST(MoveExecutorTest, RotateTranslateRotateArrivesAtTheTarget) {
  FakeDrive drive({0.8, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({0.8, 1.1, kPi}).ok());
  const protocol::MoveResult result = RunMove(move);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kArrived);
  EXPECT_NEAR(result.odom_pose.x, 0.8, 1e-9);
  EXPECT_NEAR(result.odom_pose.y, 1.1, 1e-9);
  EXPECT_NEAR(std::abs(result.odom_pose.theta), kPi, 1e-9);
  EXPECT_EQ(drive.rotations(), 2);
  EXPECT_EQ(drive.travels(), 1);
  EXPECT_GT(sonar.pings(), 20);  // polled while travelling
}

TEST(MoveExecutorTest, StopsShortOfAWallAndReportsBlocked) {
  FakeDrive drive({0.8, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveOptions options;
  options.stop_distance_m = 0.15;
  MoveExecutor move(drive, sonar, options);
  ASSERT_TRUE(move.Start({1.7, 0.8, 0.0}).ok());  // beyond the wall at x = 1.6
  const protocol::MoveResult result = RunMove(move);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kBlocked);
  // Two close pings at 1 cm per update: stopped within 2 cm inside the stop distance.
  EXPECT_GT(result.odom_pose.x, 1.6 - 0.15);
  EXPECT_LT(result.odom_pose.x, 1.6 - 0.15 + 0.02 + 1e-9);
  EXPECT_FALSE(drive.moving());
  EXPECT_GE(drive.stops(), 1);
}

TEST(MoveExecutorTest, BlockedAtOnceWhenTheObstacleIsAlreadyTooClose) {
  FakeDrive drive({1.5, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveOptions options;
  options.stop_distance_m = 0.15;
  options.blocked_pings = 1;
  MoveExecutor move(drive, sonar, options);
  ASSERT_TRUE(move.Start({1.55, 0.8, 0.0}).ok());
  EXPECT_FALSE(move.active());
  ASSERT_TRUE(move.result().has_value());
  EXPECT_EQ(move.result()->outcome, protocol::MoveOutcome::kBlocked);
  EXPECT_EQ(drive.travels(), 0);
  EXPECT_NEAR(move.result()->odom_pose.x, 1.5, 1e-12);
}

TEST(MoveExecutorTest, AbortStopsTheMotorsAndReportsThePoseReached) {
  FakeDrive drive({0.2, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({1.2, 0.8, 0.0}).ok());
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(move.Step().ok());
  ASSERT_TRUE(move.Abort().ok());
  EXPECT_FALSE(move.active());
  EXPECT_FALSE(drive.moving());
  ASSERT_TRUE(move.result().has_value());
  EXPECT_EQ(move.result()->outcome, protocol::MoveOutcome::kBlocked);
  EXPECT_NEAR(move.result()->odom_pose.x, 0.2 + 0.10, 1e-9);
}

TEST(MoveExecutorTest, AMoveToTheCurrentPoseArrivesWithoutDriving) {
  FakeDrive drive({0.5, 0.5, 0.25});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({0.5, 0.5, 0.25}).ok());
  EXPECT_FALSE(move.active());
  ASSERT_TRUE(move.result().has_value());
  EXPECT_EQ(move.result()->outcome, protocol::MoveOutcome::kArrived);
  EXPECT_EQ(drive.travels() + drive.rotations(), 0);
}

}  // namespace
}  // namespace nxtmap::robot
