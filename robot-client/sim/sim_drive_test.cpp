#include "robot-client/sim/sim_drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/fake_clock.h"
#include "robot-client/hardware/wheel_degrees.h"

namespace nxtmap::sim {
namespace {

world::World Open() {
  world::World w;
  w.name = "open";
  w.width_m = 4.0;
  w.height_m = 4.0;
  w.start = MakePose(2.0, 2.0, 0.0);
  return w;
}

SimRobotOptions Exact() {
  SimRobotOptions o;
  o.noise = {0.0, 0.0, 0.0, 0.0, 0.0};
  return o;
}

class SimDriveTest : public ::testing::Test {
 protected:
  world::World world_ = Open();
  Rng rng_{5};
  SimRobot robot_{world_, Exact(), rng_};
  FakeClock clock_;
  SimDrive drive_{robot_, clock_};
};

TEST_F(SimDriveTest, TravelTakesRobotTimeAtTheConfiguredSpeed) {
  ASSERT_TRUE(drive_.StartTravel(0.3).ok());
  EXPECT_TRUE(*drive_.Update());  // no time has passed
  EXPECT_EQ(*drive_.OdometryPose(), MakePose(2.0, 2.0, 0.0));
  clock_.Advance(FromSeconds(1.0));
  EXPECT_TRUE(*drive_.Update());
  EXPECT_NEAR(drive_.OdometryPose()->x, 2.1, 1e-9);  // 0.1 m/s
  clock_.Advance(FromSeconds(2.5));
  EXPECT_FALSE(*drive_.Update());
  EXPECT_NEAR(drive_.OdometryPose()->x, 2.3, 1e-9);
  EXPECT_NEAR(drive_.robot_time_s(), 3.5, 1e-9);
  EXPECT_FALSE(drive_.last_motion_blocked());
  EXPECT_NEAR(robot_.true_pose().x, 2.3, 1e-9);  // no noise: truth = odometry
}

TEST_F(SimDriveTest, RotationAt60DegreesPerSecond) {
  ASSERT_TRUE(drive_.StartRotate(-kPi / 2).ok());
  clock_.Advance(FromSeconds(1.0));
  EXPECT_TRUE(*drive_.Update());
  EXPECT_NEAR(drive_.OdometryPose()->theta, -DegToRad(60.0), 1e-9);
  clock_.Advance(FromSeconds(0.5));
  EXPECT_FALSE(*drive_.Update());
  EXPECT_NEAR(drive_.OdometryPose()->theta, -kPi / 2, 1e-9);
  EXPECT_NEAR(robot_.true_pose().theta, -kPi / 2, 1e-9);
}

TEST_F(SimDriveTest, StopKeepsWhatWasDriven) {
  ASSERT_TRUE(drive_.StartTravel(-0.5).ok());
  clock_.Advance(FromSeconds(2.0));
  ASSERT_TRUE(drive_.Stop().ok());
  EXPECT_FALSE(drive_.moving());
  EXPECT_NEAR(drive_.OdometryPose()->x, 1.8, 1e-9);  // backwards
  clock_.Advance(FromSeconds(5.0));
  EXPECT_FALSE(*drive_.Update());
  EXPECT_NEAR(drive_.OdometryPose()->x, 1.8, 1e-9);
}

TEST_F(SimDriveTest, ANewMotionReplacesTheOneInProgress) {
  ASSERT_TRUE(drive_.StartTravel(1.0).ok());
  clock_.Advance(FromSeconds(1.0));
  ASSERT_TRUE(drive_.StartRotate(kPi / 2).ok());  // after 0.1 m
  clock_.Advance(FromSeconds(2.0));
  EXPECT_FALSE(*drive_.Update());
  const Pose2 odom = *drive_.OdometryPose();
  EXPECT_NEAR(odom.x, 2.1, 1e-9);
  EXPECT_NEAR(odom.theta, kPi / 2, 1e-9);
}

TEST_F(SimDriveTest, SetOdometryPoseMovesOnlyTheOdometry) {
  ASSERT_TRUE(drive_.SetOdometryPose(MakePose(0.0, 0.0, kPi / 2)).ok());
  ASSERT_TRUE(drive_.StartTravel(0.2).ok());
  clock_.Advance(FromSeconds(3.0));
  EXPECT_FALSE(*drive_.Update());
  const Pose2 odom = *drive_.OdometryPose();
  EXPECT_NEAR(odom.x, 0.0, 1e-9);
  EXPECT_NEAR(odom.y, 0.2, 1e-9);
  EXPECT_NEAR(robot_.true_pose().x, 2.2, 1e-9);  // the body drove along its own heading
  EXPECT_NEAR(robot_.true_pose().y, 2.0, 1e-9);
}

TEST_F(SimDriveTest, ZeroAndNonFiniteMotions) {
  ASSERT_TRUE(drive_.StartTravel(0.0).ok());
  EXPECT_FALSE(*drive_.Update());
  const Status bad = drive_.StartRotate(std::nan(""));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kInvalidArgument);
}

TEST_F(SimDriveTest, TruthLogRecordsTimeTruthAndOdometry) {
  ASSERT_TRUE(drive_.SetOdometryPose(MakePose(0.5, 0.5, 0.0)).ok());
  ASSERT_TRUE(drive_.StartTravel(0.2).ok());
  for (int i = 0; i < 5; ++i) {
    clock_.Advance(FromSeconds(i == 3 ? 0.7 : 0.5));  // the motion ends between updates
    ASSERT_TRUE(drive_.Update().ok());
  }
  const auto& e = drive_.truth_log().entries();
  ASSERT_GE(e.size(), 5u);
  EXPECT_EQ(e.front().time_s, 0.0);
  EXPECT_EQ(e.front().true_pose, world_.start);
  EXPECT_EQ(e.front().odometry_pose, world_.start);
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_GE(e[i].time_s, e[i - 1].time_s);
  EXPECT_NEAR(e.back().time_s, 2.0, 1e-6);  // when the 0.2 m at 0.1 m/s were done
  EXPECT_NEAR(e.back().true_pose.x, 2.2, 1e-9);
  EXPECT_NEAR(e.back().odometry_pose.x, 0.7, 1e-9);
  // Idle updates add nothing.
  const std::size_t n = e.size();
  clock_.Advance(FromSeconds(1.0));
  ASSERT_TRUE(drive_.Update().ok());
  EXPECT_EQ(drive_.truth_log().entries().size(), n);
}

TEST(SimDriveSpeedTest, SpeedsAreConfigurable) {
  world::World world = Open();
  Rng rng(1);
  SimRobot robot(world, Exact(), rng);
  FakeClock clock;
  SimDriveOptions options;
  options.linear_speed_mps = 0.25;
  SimDrive drive(robot, clock, options);
  ASSERT_TRUE(drive.StartTravel(0.5).ok());
  clock.Advance(FromSeconds(1.0));
  EXPECT_TRUE(*drive.Update());
  EXPECT_NEAR(drive.OdometryPose()->x, 2.25, 1e-9);
}

// The wheels turn by the commanded motion: 0.1 m is 0.1 / (pi x 0.056) turns, 204.6 degrees;
// a quarter turn in place turns each wheel pi/2 x 0.06 m of arc the opposite ways, 192.9.
TEST_F(SimDriveTest, WheelCountsFollowTheCommandedMotion) {
  EXPECT_EQ(*drive_.WheelRotationCounts(), (robot::WheelCounts{0, 0}));
  ASSERT_TRUE(drive_.StartTravel(0.1).ok());
  clock_.Advance(FromSeconds(0.5));  // half way
  robot::WheelCounts half = *drive_.WheelRotationCounts();
  EXPECT_EQ(half.left_deg, 102);
  EXPECT_EQ(half.right_deg, 102);
  clock_.Advance(FromSeconds(1.0));
  ASSERT_FALSE(*drive_.Update());
  const double travel_deg = robot::WheelDegreesForDistance(0.1, 0.056);
  EXPECT_EQ(drive_.WheelRotationCounts()->left_deg, std::lround(travel_deg));  // 205
  EXPECT_EQ(drive_.WheelRotationCounts()->right_deg, std::lround(travel_deg));
  ASSERT_TRUE(drive_.StartRotate(kPi / 2).ok());
  clock_.Advance(FromSeconds(2.0));
  ASSERT_FALSE(*drive_.Update());
  const double turn_deg = robot::WheelDegreesForTurn(kPi / 2, 0.12, 0.056);
  EXPECT_EQ(drive_.WheelRotationCounts()->left_deg, std::lround(travel_deg - turn_deg));
  EXPECT_EQ(drive_.WheelRotationCounts()->right_deg, std::lround(travel_deg + turn_deg));
  // Backwards undoes the travel; setting the odometry leaves the counts alone.
  ASSERT_TRUE(drive_.SetOdometryPose(MakePose(0.0, 0.0, 0.0)).ok());
  ASSERT_TRUE(drive_.StartTravel(-0.1).ok());
  clock_.Advance(FromSeconds(2.0));
  ASSERT_FALSE(*drive_.Update());
  EXPECT_EQ(drive_.WheelRotationCounts()->left_deg, std::lround(-turn_deg));
  EXPECT_EQ(drive_.WheelRotationCounts()->right_deg, std::lround(turn_deg));
}

// A read at rest changes nothing: robot_time_s() stays the time of the last update, so a
// run's recorded times are the same with the counts reported as without.
TEST_F(SimDriveTest, ReadingTheCountsAtRestLeavesTheRobotTime) {
  ASSERT_TRUE(drive_.StartTravel(0.1).ok());
  clock_.Advance(FromSeconds(1.5));
  ASSERT_FALSE(*drive_.Update());
  const double t = drive_.robot_time_s();
  clock_.Advance(FromSeconds(0.25));  // a ping's time, say
  ASSERT_TRUE(drive_.WheelRotationCounts().ok());
  EXPECT_EQ(drive_.robot_time_s(), t);
}

TEST(SimDriveWheelTest, WheelCountsUseTheConfiguredWheelsAndStopAtAContact) {
  world::World world = Open();  // the wall 2 m ahead
  Rng rng(1);
  SimRobot robot(world, Exact(), rng);
  FakeClock clock;
  SimDriveOptions options;
  options.wheel_diameter_m = 0.1;
  options.linear_speed_mps = 1.0;
  SimDrive drive(robot, clock, options);
  ASSERT_TRUE(drive.StartTravel(5.0).ok());
  clock.Advance(FromSeconds(10.0));
  ASSERT_FALSE(*drive.Update());
  ASSERT_TRUE(drive.last_motion_blocked());
  const double driven_m = drive.OdometryPose()->x - 2.0;
  EXPECT_LT(driven_m, 2.0);
  EXPECT_NEAR(drive.WheelRotationCounts()->left_deg, robot::WheelDegreesForDistance(driven_m, 0.1),
              0.5);
  EXPECT_EQ(drive.WheelRotationCounts()->left_deg, drive.WheelRotationCounts()->right_deg);
}

}  // namespace
}  // namespace nxtmap::sim
