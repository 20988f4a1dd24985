// NxtDrive at rest on the strict virtual brick at Bluetooth latency: once a motion has
// ended braked and still, the pose and the next start cost no GETOUTPUTSTATE (each poll is
// two round trips, and a sweep asks for the pose twice a reading), and the odometry stays
// true to the wheels over many such turns.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "common/angle.h"
#include "robot-client/nxt/loopback_brick_fixture.h"
#include "robot-client/nxt/nxt_drive.h"

namespace nxtmap::nxt {
namespace {

using std::chrono::milliseconds;

class NxtDriveRestTest : public testing::LoopbackBrickTest {
 protected:
  void Start(milliseconds telegram) {
    StartBrick("name: empty\nsize: [1.6, 1.6]\nwalls: true\nstart: [0.8, 0.8, 0.0]\n",
               telegram);
    auto made = NxtDrive::Create(brick(), clock_);
    ASSERT_TRUE(made.ok()) << made.error().ToString();
    drive_ = std::move(made).value();
  }
  void Finish() {
    for (int i = 0; i < 1000; ++i) {
      Result<bool> moving = drive_->Update();
      ASSERT_TRUE(moving.ok()) << moving.error().ToString();
      if (!*moving) return;
    }
    FAIL() << "the motion did not end";
  }
  int Polls() const { return stream_->telegrams(kGetOutputState); }

  std::unique_ptr<NxtDrive> drive_;
};

TEST_F(NxtDriveRestTest, AtRestThePoseAndTheNextStartAskTheBrickNothing) {
  Start(milliseconds(60));
  ASSERT_TRUE(drive_->StartRotate(DegToRad(15.0)).ok());
  Finish();
  const int polls = Polls();
  const Result<Pose2> pose = drive_->OdometryPose();
  ASSERT_TRUE(pose.ok());
  EXPECT_EQ(Polls(), polls);
  EXPECT_NEAR(RadToDeg(pose->theta), 15.0, 1.0);
  const int commands = stream_->telegrams(kSetOutputState);
  ASSERT_TRUE(drive_->StartRotate(DegToRad(15.0)).ok());
  EXPECT_EQ(Polls(), polls) << "a start at rest polled first";
  EXPECT_GT(stream_->telegrams(kSetOutputState), commands);
  Finish();
  // Moving again, the pose is asked of the brick.
  ASSERT_TRUE(drive_->StartTravel(0.2).ok());
  const int before = Polls();
  ASSERT_TRUE(drive_->OdometryPose().ok());
  EXPECT_EQ(Polls(), before + 2);
  ASSERT_TRUE(drive_->Stop().ok());
  // A stop is braked but not yet seen at rest: the pose is read again.
  const int after_stop = Polls();
  ASSERT_TRUE(drive_->OdometryPose().ok());
  EXPECT_EQ(Polls(), after_stop + 2);
}

TEST_F(NxtDriveRestTest, ASlowLinksTurnEndsAfterOneReadingAndTheOdometryStaysTrue) {
  Start(milliseconds(60));
  // Twenty-three turns of a sweep: the heading the odometry believes against the body's.
  int most_polls = 0;
  for (int i = 0; i < 23; ++i) {
    const int before = Polls();
    ASSERT_TRUE(drive_->StartRotate(DegToRad(15.0)).ok());
    Finish();
    most_polls = std::max(most_polls, (Polls() - before) / 2);
  }
  std::cout << "[rest] most polls of a 15 degree turn at 60 ms: " << most_polls << "\n";
  // Polls to time the brakes, and one that finds the wheels held, asked for long after
  // the brake (on a fast link two agreeing polls would be needed).
  EXPECT_LE(most_polls, 3);
  const Result<Pose2> odom = drive_->OdometryPose();
  ASSERT_TRUE(odom.ok());
  ASSERT_TRUE(drive_->SetOdometryPose(*odom).ok());  // a real poll: the counts now
  const Result<Pose2> polled = drive_->OdometryPose();
  ASSERT_TRUE(polled.ok());
  // Nothing moved between the last turn's rest and the fresh reading.
  EXPECT_NEAR(AngleDiff(polled->theta, odom->theta), 0.0, 1e-9);
  EXPECT_NEAR(RadToDeg(AngleDiff(virtual_brick().TruePose().theta, odom->theta)), 0.0, 3.0);
  EXPECT_NEAR(RadToDeg(AngleDiff(odom->theta, DegToRad(23 * 15.0))), 0.0, 23 * 1.0);
}

}  // namespace
}  // namespace nxtmap::nxt
