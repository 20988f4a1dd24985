// Motion noise over 1,000 moves: the true motion of a 0.3 m
// travel and of a 90 degree turn, driven through SimDrive, has the calibrated mean and
// spread, while the odometry reports exactly the commanded motion.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/fake_clock.h"
#include "robot-client/sim/motion_noise.h"
#include "robot-client/sim/sim_drive.h"

namespace nxtmap::sim {
namespace {

constexpr int kMoves = 1000;

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
};
Stats Of(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

world::World OpenWorld() {
  world::World w;
  w.name = "open";
  w.width_m = 10.0;
  w.height_m = 10.0;
  w.walls = false;
  w.start = MakePose(5.0, 5.0, 0.0);
  return w;
}

// Runs one commanded motion to completion from the start pose; returns the true pose.
template <typename StartFn>
Pose2 RunOnce(SimRobot& robot, FakeClock& clock, StartFn start) {
  robot.SetTruePose(robot.world().start);
  SimDrive drive(robot, clock);
  EXPECT_TRUE(start(drive).ok());
  clock.Advance(FromSeconds(10.0));
  const auto moving = drive.Update();
  EXPECT_TRUE(moving.ok() && !*moving);
  return robot.true_pose();
}

TEST(MotionNoiseTest, TravelOf30cmOver1000Moves) {
  const world::World world = OpenWorld();
  Rng rng(20261213);
  SimRobot robot(world, {}, rng);
  FakeClock clock;
  std::vector<double> distance, heading, lateral;
  for (int i = 0; i < kMoves; ++i) {
    const Pose2 p = RunOnce(robot, clock, [](SimDrive& d) { return d.StartTravel(0.3); });
    distance.push_back(p.x - 5.0);
    lateral.push_back(p.y - 5.0);
    heading.push_back(p.theta);
  }
  const Stats d = Of(distance), h = Of(heading), y = Of(lateral);
  // Distance: sigma 1.5 % of 0.3 m = 4.5 mm; the mean of 1,000 within 4 standard errors.
  EXPECT_NEAR(d.mean, 0.3, 4 * 0.0045 / std::sqrt(kMoves));
  EXPECT_GT(d.sd, 0.0037);
  EXPECT_LT(d.sd, 0.0053);
  // Heading drift: sigma 1 degree per metre, 0.3 degrees here; a straight line stays tight.
  EXPECT_NEAR(h.mean, 0.0, 4 * 0.00525 / std::sqrt(kMoves));
  EXPECT_GT(h.sd, 0.0043);
  EXPECT_LT(h.sd, 0.0062);
  EXPECT_LT(y.sd, 0.002);  // the drift bends the path: half the heading change, on average
  // "A few percent on distance": every one of the 1,000 within 6 %.
  for (double x : distance) EXPECT_NEAR(x, 0.3, 0.018);
}

TEST(MotionNoiseTest, TurnOf90DegreesOver1000Moves) {
  const world::World world = OpenWorld();
  Rng rng(4);
  SimRobot robot(world, {}, rng);
  FakeClock clock;
  std::vector<double> error_deg, position;
  int beyond_5_deg = 0;
  for (int i = 0; i < kMoves; ++i) {
    const Pose2 p = RunOnce(robot, clock, [](SimDrive& d) { return d.StartRotate(kPi / 2); });
    const double e = RadToDeg(AngleDiff(p.theta, kPi / 2));
    error_deg.push_back(e);
    position.push_back(Distance(p.Position(), {5.0, 5.0}));
    if (std::abs(e) > 5.0) ++beyond_5_deg;
  }
  const Stats e = Of(error_deg);
  // sigma 1.8 % of 90 degrees = 1.62 degrees: "up to about 5 degrees" is 3 sigma.
  EXPECT_NEAR(e.mean, 0.0, 4 * 1.62 / std::sqrt(kMoves));
  EXPECT_GT(e.sd, 1.35);
  EXPECT_LT(e.sd, 1.9);
  EXPECT_LT(beyond_5_deg, kMoves / 100);
  for (double d : position) EXPECT_LT(d, 1e-12);  // a turn in place stays in place
}

TEST(MotionNoiseTest, OdometryReportsTheCommandedMotion) {
  const world::World world = OpenWorld();
  Rng rng(7);
  SimRobot robot(world, {}, rng);
  FakeClock clock;
  SimDrive drive(robot, clock);
  ASSERT_TRUE(drive.StartRotate(kPi / 2).ok());
  clock.Advance(FromSeconds(5.0));
  ASSERT_TRUE(drive.Update().ok());
  ASSERT_TRUE(drive.StartTravel(0.3).ok());
  clock.Advance(FromSeconds(5.0));
  ASSERT_TRUE(drive.Update().ok());
  const Pose2 odom = *drive.OdometryPose();
  EXPECT_NEAR(odom.x, 5.0, 1e-9);
  EXPECT_NEAR(odom.y, 5.3, 1e-9);
  EXPECT_NEAR(odom.theta, kPi / 2, 1e-9);
  EXPECT_GT(Distance(robot.true_pose().Position(), odom.Position()), 1e-4);  // truth differs
}

TEST(MotionNoiseTest, BiasShiftsTheMeanAndZeroNoiseIsExact) {
  MotionNoiseOptions noise;
  noise.distance_bias = 0.05;
  noise.rotation_bias = -0.02;
  Rng rng(1);
  double distance = 0.0, turn = 0.0;
  for (int i = 0; i < kMoves; ++i) {
    const MotionError e = SampleMotionError(noise, rng);
    distance += ApplyMotionError(e, {0.3, 0.0}).forward_m;
    turn += ApplyMotionError(e, {0.0, 1.0}).turn_rad;
  }
  EXPECT_NEAR(distance / kMoves, 0.315, 0.001);
  EXPECT_NEAR(turn / kMoves, 0.98, 0.003);

  const MotionNoiseOptions none{0.0, 0.0, 0.0, 0.0, 0.0};
  const MotionError exact = SampleMotionError(none, rng);
  const BodyMotion m = ApplyMotionError(exact, {0.3, 0.5});
  EXPECT_DOUBLE_EQ(m.forward_m, 0.3);
  EXPECT_DOUBLE_EQ(m.turn_rad, 0.5);
}

TEST(MotionNoiseTest, DriftDependsOnTheSignOfTheDistance) {
  MotionError e;
  e.heading_drift_rad_per_m = 0.1;
  EXPECT_DOUBLE_EQ(ApplyMotionError(e, {0.5, 0.0}).turn_rad, 0.05);
  EXPECT_DOUBLE_EQ(ApplyMotionError(e, {-0.5, 0.0}).turn_rad, -0.05);
}

}  // namespace
}  // namespace nxtmap::sim
