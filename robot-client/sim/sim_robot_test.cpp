// The obstacle stop: a travel toward a wall or an obstacle
// stops at contact, the body never penetrates, and the odometry keeps what the wheels did.
#include "robot-client/sim/sim_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/fake_clock.h"
#include "common/world/arenas.h"
#include "common/world/geometry.h"
#include "robot-client/sim/sim_drive.h"

namespace nxtmap::sim {
namespace {

world::World Walled(double w, double h, Pose2 start) {
  world::World world;
  world.name = "walled";
  world.width_m = w;
  world.height_m = h;
  world.start = start;
  return world;
}

// Drives `drive` in 50 ms ticks until the motion ends, checking after every tick that the
// body does not penetrate anything.
void RunChecked(SimDrive& drive, FakeClock& clock) {
  const SimRobot& robot = drive.robot();
  for (int tick = 0; tick < 10000; ++tick) {
    clock.Advance(FromSeconds(0.05));
    const auto moving = drive.Update();
    ASSERT_TRUE(moving.ok());
    ASSERT_FALSE(world::DiscCollides(robot.surfaces(), robot.true_pose().Position(), robot.radius_m()))
        << "penetrated at tick " << tick;
    if (!*moving) return;
  }
  FAIL() << "the motion never ended";
}

TEST(ObstacleStopTest, TravelTowardAWallStopsAtContact) {
  const world::World world = Walled(1.6, 1.6, MakePose(0.8, 0.8, 0.0));
  Rng rng(11);
  SimRobot robot(world, {}, rng);
  FakeClock clock;
  SimDrive drive(robot, clock);
  ASSERT_TRUE(drive.StartTravel(1.0).ok());
  RunChecked(drive, clock);
  EXPECT_TRUE(drive.last_motion_blocked());
  EXPECT_TRUE(robot.in_contact());
  EXPECT_FALSE(drive.moving());
  // Touching the right wall: its distance is the radius.
  EXPECT_NEAR(world::DistanceToNearestSurface(world, robot.true_pose().Position()), 0.08, 1e-6);
  EXPECT_NEAR(robot.true_pose().x, 1.6 - 0.08, 0.002);  // heading drift: slightly off axis
  // The odometry counts the wheels until the stop: about 0.72 m (true distance / scale),
  // never the commanded metre.
  const Pose2 odom = *drive.OdometryPose();
  EXPECT_NEAR(odom.x - 0.8, 0.72, 0.72 * 0.06);
  EXPECT_LT(odom.x, 1.8 - 0.05);
  // Stopped for good: more time changes nothing.
  clock.Advance(FromSeconds(5.0));
  EXPECT_FALSE(*drive.Update());
  EXPECT_EQ(*drive.OdometryPose(), odom);
}

TEST(ObstacleStopTest, AfterContactTheRobotCanTurnAndBackAway) {
  const world::World world = Walled(1.6, 1.6, MakePose(0.8, 0.8, 0.0));
  Rng rng(12);
  SimRobot robot(world, {}, rng);
  FakeClock clock;
  SimDrive drive(robot, clock);
  ASSERT_TRUE(drive.StartTravel(1.0).ok());
  RunChecked(drive, clock);
  ASSERT_TRUE(drive.last_motion_blocked());
  const double x_at_wall = robot.true_pose().x;
  ASSERT_TRUE(drive.StartRotate(kPi / 4).ok());  // a disc turns freely against a wall
  RunChecked(drive, clock);
  EXPECT_FALSE(drive.last_motion_blocked());
  ASSERT_TRUE(drive.StartTravel(-0.2).ok());
  RunChecked(drive, clock);
  EXPECT_FALSE(drive.last_motion_blocked());
  EXPECT_LT(robot.true_pose().x, x_at_wall - 0.1);
}

TEST(ObstacleStopTest, TravelTowardABoxAndACan) {
  world::World world = Walled(1.6, 1.6, MakePose(0.4, 0.8, 0.0));
  world.obstacles = {{world::Box{{1.0, 0.6}, 0.2, 0.4}, world::Material::kNormal}};
  Rng rng(13);
  SimRobot robot(world, {}, rng);
  FakeClock clock;
  SimDrive drive(robot, clock);
  ASSERT_TRUE(drive.StartTravel(0.8).ok());
  RunChecked(drive, clock);
  EXPECT_TRUE(drive.last_motion_blocked());
  EXPECT_NEAR(robot.true_pose().x, 1.0 - 0.08, 0.002);

  world::World cans = Walled(1.6, 1.6, MakePose(0.4, 0.8, 0.0));
  cans.obstacles = {{world::Circle{{0.9, 0.8}, 0.033}, world::Material::kNormal}};
  SimRobot robot2(cans, {}, rng);
  SimDrive drive2(robot2, clock);
  ASSERT_TRUE(drive2.StartTravel(0.8).ok());
  RunChecked(drive2, clock);
  EXPECT_TRUE(drive2.last_motion_blocked());
  EXPECT_NEAR(Distance(robot2.true_pose().Position(), {0.9, 0.8}), 0.113, 1e-6);
}

// Random travels in the cluttered arena from random clear poses: never a penetration.
TEST(ObstacleStopTest, NeverPenetratesInAClutteredArena) {
  const auto world = world::BuiltInArena("cluttered");
  ASSERT_TRUE(world.ok());
  Rng rng(99);
  SimRobot robot(*world, {}, rng);
  FakeClock clock;
  SimDrive drive(robot, clock);
  int blocked = 0;
  for (int i = 0; i < 150; ++i) {
    Pose2 pose;
    do {
      pose = MakePose(rng.Uniform(0.1, 1.5), rng.Uniform(0.1, 1.5), rng.Uniform(-kPi, kPi));
    } while (world::DiscCollides(robot.surfaces(), pose.Position(), robot.radius_m()));
    robot.SetTruePose(pose);
    ASSERT_TRUE(drive.StartTravel(rng.Uniform(-0.6, 0.6)).ok());
    RunChecked(drive, clock);
    if (drive.last_motion_blocked()) ++blocked;
  }
  EXPECT_GT(blocked, 20);  // the test did exercise contacts
}

TEST(SimRobotTest, MoveReturnsTheFractionDoneBeforeContact) {
  world::World world = Walled(1.0, 1.0, MakePose(0.5, 0.5, 0.0));
  SimRobotOptions options;
  options.noise = {0.0, 0.0, 0.0, 0.0, 0.0};
  Rng rng(1);
  SimRobot robot(world, options, rng);
  robot.BeginMotion();
  EXPECT_DOUBLE_EQ(robot.Move({0.2, 0.0}), 1.0);
  EXPECT_NEAR(robot.true_pose().x, 0.7, 1e-12);
  // 0.22 m to go before contact (1.0 - 0.08 - 0.7) out of 0.44.
  EXPECT_NEAR(robot.Move({0.44, 0.0}), 0.5, 1e-6);
  EXPECT_TRUE(robot.in_contact());
  EXPECT_DOUBLE_EQ(robot.Move({0.1, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(robot.Move({0.0, 1.0}), 1.0);  // turning in contact is free
  EXPECT_NEAR(robot.true_pose().theta, 1.0, 1e-12);
}

TEST(SimRobotTest, CheckStartClear) {
  world::World world = Walled(1.6, 1.6, MakePose(0.8, 0.8, 0.0));
  EXPECT_TRUE(CheckStartClear(world, 0.08).ok());
  world.obstacles = {{world::Circle{{0.9, 0.8}, 0.05}, world::Material::kNormal}};
  const Status s = CheckStartClear(world, 0.08);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(s.error().message.find("walled"), std::string::npos);
  world.start = MakePose(0.05, 0.8, 0.0);
  world.obstacles.clear();
  EXPECT_FALSE(CheckStartClear(world, 0.08).ok());  // through the wall
}

TEST(SimRobotTest, ABodyPlacedOverlappingAWallCanOnlyMoveOutOfIt) {
  world::World world = Walled(1.6, 1.6, MakePose(0.05, 0.8, 0.0));  // 3 cm into the left wall
  SimRobotOptions options;
  options.noise = {0.0, 0.0, 0.0, 0.0, 0.0};
  Rng rng(1);
  SimRobot robot(world, options, rng);
  robot.BeginMotion();
  EXPECT_DOUBLE_EQ(robot.Move({-0.1, 0.0}), 0.0);  // deeper: refused
  EXPECT_DOUBLE_EQ(robot.Move({0.1, 0.0}), 1.0);   // out: free
  EXPECT_NEAR(robot.true_pose().x, 0.15, 1e-12);
}

// Every built-in arena leaves the simulated robot's body (its default radius) clear of
// every surface at the start pose, so a simulated session can start on any of them.
TEST(SimRobotArenaTest, EveryBuiltInArenaStartsTheRobotClear) {
  for (const auto& name : world::BuiltInArenaNames()) {
    SCOPED_TRACE(name);
    const auto w = world::BuiltInArena(name);
    ASSERT_TRUE(w.ok()) << w.error().ToString();
    EXPECT_TRUE(CheckStartClear(*w, SimRobotOptions{}.radius_m).ok());
  }
}

}  // namespace
}  // namespace nxtmap::sim
