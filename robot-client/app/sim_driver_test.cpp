#include "robot-client/app/sim_driver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"

namespace nxtmap::robot {
namespace {

// An open 4 m x 4 m room: the move sequence below never reaches a wall.
world::World OpenRoom() {
  world::World w;
  w.name = "open";
  w.width_m = 4.0;
  w.height_m = 4.0;
  w.start = MakePose(2.0, 2.0, 0.0);
  return w;
}

// Drives a 0.5 m square twice (travel, quarter turn, eight times over) on the driver's
// own clock (a FakeClock: SleepFor advances it), then returns how far the true pose is
// from the odometry: position error (m) plus the heading error (rad) as 0.1 m per rad.
double OdometryErrorAfterSquares(const sim::SimOptions& sim, std::uint64_t seed) {
  DriverOptions options;
  options.seed = seed;
  options.sim = sim;
  SimDriver driver(OpenRoom(), options);
  RobotHardware hw = driver.hardware();
  const auto finish = [&hw] {
    while (*hw.drive.Update()) hw.clock.SleepFor(std::chrono::milliseconds(20));
  };
  for (int side = 0; side < 8; ++side) {
    EXPECT_TRUE(hw.drive.StartTravel(0.5).ok());
    finish();
    EXPECT_TRUE(hw.drive.StartRotate(kPi / 2).ok());
    finish();
  }
  const Pose2 odometry = *hw.drive.OdometryPose();
  EXPECT_EQ(odometry, driver.odometry_pose());
  const Pose2& truth = driver.true_pose();
  return std::hypot(truth.x - odometry.x, truth.y - odometry.y) +
         0.1 * std::abs(AngleDiff(truth.theta, odometry.theta));
}

TEST(SimDriverTest, NoisierConfiguredMotionDriftsFurtherFromTheOdometry) {
  sim::SimOptions noisy;
  noisy.robot.noise.rotation_sigma = 0.15;
  noisy.robot.noise.distance_sigma = 0.1;
  noisy.robot.noise.heading_drift_sigma_rad_per_m = 0.15;
  double default_sum = 0.0, noisy_sum = 0.0;
  constexpr int kSeeds = 10;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    default_sum += OdometryErrorAfterSquares(sim::SimOptions{}, seed);
    noisy_sum += OdometryErrorAfterSquares(noisy, seed);
  }
  // The defaults: 1.8 % turn sigma, 1.5 % distance: a few centimetres after 4 m.
  EXPECT_LT(default_sum / kSeeds, 0.15);
  EXPECT_GT(noisy_sum, 3.0 * default_sum) << default_sum / kSeeds << " " << noisy_sum / kSeeds;
  // The same seed and options give the same run.
  EXPECT_EQ(OdometryErrorAfterSquares(noisy, 4), OdometryErrorAfterSquares(noisy, 4));
}

TEST(SimDriverTest, ExactConfiguredMotionFollowsTheOdometry) {
  sim::SimOptions exact;
  exact.robot.noise = {0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_NEAR(OdometryErrorAfterSquares(exact, 1), 0.0, 1e-9);
}

TEST(SimDriverTest, ConfiguredSpeedsSonarAndPingTimeAreUsed) {
  DriverOptions options;
  options.sim.drive.linear_speed_mps = 0.25;
  options.sim.sonar.max_range_m = 1.5;
  options.sim.sonar.half_angle_rad = DegToRad(10.0);
  options.sim.sonar.max_error_m = 0.02;
  options.sim.ping_duration_s = 0.5;
  SimDriver driver(OpenRoom(), options);
  protocol::Capabilities capabilities;
  driver.Describe(capabilities);
  EXPECT_EQ(capabilities.sonar_range_m, 1.5);
  EXPECT_EQ(capabilities.sonar_half_angle_rad, DegToRad(10.0));
  EXPECT_EQ(capabilities.sonar_error_m, 0.02);

  RobotHardware hw = driver.hardware();
  const TimePoint before = hw.clock.Now();
  ASSERT_TRUE(hw.sensor.Ping().ok());
  EXPECT_NEAR(ToSeconds(hw.clock.Now() - before), 0.5, 1e-9);
  ASSERT_TRUE(hw.drive.StartTravel(1.0).ok());
  hw.clock.SleepFor(std::chrono::seconds(2));
  EXPECT_TRUE(*hw.drive.Update());
  EXPECT_NEAR(driver.odometry_pose().x, 2.5, 1e-9);  // 2 s at 0.25 m/s
}

}  // namespace
}  // namespace nxtmap::robot
