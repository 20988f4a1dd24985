// MoveExecutor's predicted stop against the real NXT driver (NxtDrive, NxtUltrasonic) on the
// virtual brick, in-process on one FakeClock that both share, each telegram costing the
// link's latency (docs/nxt.md §1.8): the stop distance holds at 10, 60 and 150 ms a
// telegram, and without the prediction it does not.

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "common/world/world_file.h"
#include "robot-client/app/move_executor.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/nxt/nxt_drive.h"
#include "robot-client/nxt/nxt_ultrasonic.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/virtual_nxt/loopback_brick_stream.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace nxtmap::robot {
namespace {

using nxt::LoopbackBrickStream;

constexpr double kWallXM = 2.0;

// Drives the NXT from x = 0.3 m (after a first travel to x = 0.8 m when `warm_up`) towards
// the wall at x = 2 m (a move to beyond it), each telegram costing `telegram_duration`;
// returns the sonar's true distance to the wall once the robot is at rest (the sonar sits
// at the body's centre; the body touches the wall at 0.08 m).
double RestingRangeOnVirtualNxt(Duration telegram_duration, bool predict_stop,
                                bool warm_up = true) {
  auto world = world::ParseWorld(
      "name: corridor\nsize: [2.0, 2.0]\nwalls: true\nstart: [0.3, 1.0, 0.0]\n", "test world");
  EXPECT_TRUE(world.ok()) << world.error().ToString();
  if (!world.ok()) return -1.0;
  Rng body_rng(20261213), sonar_rng(4);
  FakeClock clock;
  sim::SimRobot body(*world, sim::SimRobotOptions{}, body_rng);
  nxt::VirtualBrickOptions brick_options;
  brick_options.telegram_duration = telegram_duration;
  // The stop margins were measured against the seed's sensor (0.5 m, no bias): the NXT
  // model's bias (a reading 1.5 cm long at 15 cm) would move the resting range itself.
  brick_options.sonar = sim::SeedSonarOptions();
  nxt::VirtualBrick virtual_brick(body, clock, sonar_rng, brick_options);
  LoopbackBrickStream stream(virtual_brick);
  nxt::NxtBrick brick(stream);
  auto drive = nxt::NxtDrive::Create(brick, clock);
  EXPECT_TRUE(drive.ok()) << drive.error().ToString();
  auto sonar = nxt::NxtUltrasonic::Create(brick, clock);
  EXPECT_TRUE(sonar.ok()) << sonar.error().ToString();
  if (!drive.ok() || !sonar.ok()) return -1.0;
  // The odometry in the world's frame, so targets and the wall share one.
  EXPECT_TRUE((*drive)->SetOdometryPose({0.3, 1.0, 0.0}).ok());

  MoveOptions options;
  options.stop_distance_m = 0.15;
  options.predict_stop = predict_stop;
  MoveExecutor move(**drive, **sonar, options);
  auto run = [&move](const Pose2& target) {
    EXPECT_TRUE(move.Start(target).ok());
    for (int i = 0; i < 10000 && move.active(); ++i) {
      Result<bool> moving = move.Step();
      EXPECT_TRUE(moving.ok()) << moving.error().ToString();
      if (!moving.ok()) break;
    }
    EXPECT_FALSE(move.active());
    return move.result().value_or(protocol::MoveResult{}).outcome;
  };
  if (warm_up) {
    EXPECT_EQ(run({0.8, 1.0, 0.0}), protocol::MoveOutcome::kArrived);
  }
  EXPECT_EQ(run({2.5, 1.0, 0.0}), protocol::MoveOutcome::kBlocked);
  // Let the brake settle before the true pose is read.
  for (int i = 0; i < 20; ++i) {
    Result<bool> moving = (*drive)->Update();
    if (!moving.ok() || !*moving) break;
  }
  clock.Advance(std::chrono::milliseconds(500));
  EXPECT_TRUE((*drive)->Update().ok());
  const double range_m = kWallXM - virtual_brick.TruePose().x;
  ::testing::Test::RecordProperty(
      "resting_range_m_" +
          std::to_string(telegram_duration / std::chrono::milliseconds(1)) + "ms" +
          (predict_stop ? "" : "_unpredicted") + (warm_up ? "" : "_first_travel"),
      std::to_string(range_m));
  return range_m;
}

TEST(MoveExecutorOnVirtualNxtTest, KeepsTheStopDistanceAt10To150MsATelegram) {
  for (const int ms : {10, 60, 150}) {
    const double range_m = RestingRangeOnVirtualNxt(std::chrono::milliseconds(ms), true);
    EXPECT_GE(range_m, 0.12) << ms << " ms";
    EXPECT_LE(range_m, 0.6) << ms << " ms";
  }
}

TEST(MoveExecutorOnVirtualNxtTest, AFirstTravelKeepsTheStopDistanceToo) {
  // No rate learned from an earlier travel: the echoes (0.5 m reliable) must measure it.
  for (const int ms : {10, 60, 150}) {
    EXPECT_GE(RestingRangeOnVirtualNxt(std::chrono::milliseconds(ms), true, false), 0.12)
        << ms << " ms";
  }
}

TEST(MoveExecutorOnVirtualNxtTest, WithoutPredictionTheStopDistanceIsLostOnASlowLink) {
  RestingRangeOnVirtualNxt(std::chrono::milliseconds(10), false);
  EXPECT_LT(RestingRangeOnVirtualNxt(std::chrono::milliseconds(60), false), 0.12);
  EXPECT_LT(RestingRangeOnVirtualNxt(std::chrono::milliseconds(150), false), 0.12);
}

}  // namespace
}  // namespace nxtmap::robot
