#include "server/app/robot/sim_host.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/angle.h"
#include "common/clock.h"
#include "common/world/arenas.h"
#include "protocol/connection.h"
#include "server/app/robot/protocol_robot.h"

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;

struct SquareRun {
  double drift_m = 0.0;  // true position against the odometry's after the moves
  protocol::Capabilities capabilities;
};

// Starts a SimHost in the default arena, handshakes over its link and sends the same
// moves every time (a 0.2 m square beside the start, twice, clear of every obstacle),
// then compares the simulator's true pose with the odometry the robot reports.
SquareRun DriveSquare(const SimHostOptions& options) {
  SquareRun run;
  Result<world::World> world = world::LoadWorld("default");
  EXPECT_TRUE(world.ok());
  Result<std::unique_ptr<SimHost>> host = SimHost::Start(*world, options);
  EXPECT_TRUE(host.ok());
  std::unique_ptr<ByteStream> stream = (*host)->TakeServerStream();
  SteadyClock clock;
  protocol::Connection connection(*stream, clock);
  Result<protocol::HelloAck> ack = protocol::Handshake(connection, protocol::Hello{}, 5s);
  EXPECT_TRUE(ack.ok()) << ack.error().ToString();
  if (!ack.ok()) return run;
  run.capabilities = ack->capabilities;
  ProtocolRobot robot(connection);
  const Pose2 square[] = {MakePose(1.0, 0.8, -kPi / 2), MakePose(1.0, 0.6, kPi),
                          MakePose(0.8, 0.6, kPi / 2), MakePose(0.8, 0.8, 0.0)};
  for (int round = 0; round < 2; ++round) {
    for (const Pose2& target : square) {
      Result<RobotMoveResult> moved = robot.MoveTo(target);
      EXPECT_TRUE(moved.ok()) << moved.error().ToString();
    }
  }
  Result<Pose2> odometry = robot.GetPose();
  EXPECT_TRUE(odometry.ok());
  const SimTruth truth = (*host)->Truth();
  run.drift_m = std::hypot(truth.true_pose.x - odometry->x, truth.true_pose.y - odometry->y);
  return run;
}

TEST(SimHostTest, ConfiguredNoisierMotionDriftsFurtherThanTheDefault) {
  SimHostOptions noisy;
  noisy.sim.robot.noise.rotation_sigma = 0.15;
  noisy.sim.robot.noise.distance_sigma = 0.1;
  noisy.sim.robot.noise.heading_drift_sigma_rad_per_m = 0.2;
  double default_drift = 0.0, noisy_drift = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SimHostOptions plain;
    plain.seed = seed;
    noisy.seed = seed;
    default_drift += DriveSquare(plain).drift_m;
    noisy_drift += DriveSquare(noisy).drift_m;
  }
  EXPECT_GT(noisy_drift, 3.0 * default_drift) << default_drift / 4 << " m, " << noisy_drift / 4 << " m";
}

TEST(SimHostTest, TheRobotDescribesTheConfiguredSonar) {
  SimHostOptions options;
  options.sim.sonar.max_range_m = 1.25;
  options.sim.sonar.half_angle_rad = DegToRad(12.0);
  const SquareRun run = DriveSquare(options);
  EXPECT_EQ(run.capabilities.sonar_range_m, 1.25);
  EXPECT_EQ(run.capabilities.sonar_half_angle_rad, DegToRad(12.0));
}

}  // namespace
}  // namespace nxtmap::app
