#pragma once
// The simulated robot as a RobotDriver: a world, the simulated body, drive and sonar
// (robot-client/sim/), their generators and the robot's clock (as fast as possible, real
// time, or scaled). Beyond the RobotDriver interface it answers what only a simulator
// knows, the true pose and the robot's clock, for the in-process host
// (server/app/robot/sim_host.h). Not thread-safe: a caller reading the truth while the command
// loop runs serialises the two (SimHost wraps the hardware in a lock).

#include <memory>
#include <string>

#include "common/clock.h"
#include "common/fake_clock.h"
#include "common/pose2.h"
#include "common/rng.h"
#include "robot-client/app/robot_driver.h"
#include "robot-client/app/scaled_clock.h"
#include "robot-client/sim/sim_drive.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/sim/sim_sonar.h"
#include "common/world/world.h"

namespace nxtmap::robot {

// The battery the simulated robot reports (BATTERY_REPORT): six fresh AA cells, as the
// virtual brick's default.
inline constexpr int kSimBatteryMillivolts = 8100;

class SimDriver final : public RobotDriver {
 public:
  // Uses options.seed, realtime, speed, truth_log and sim (the simulator's options);
  // options.world is not read (the world is given).
  SimDriver(world::World world, const DriverOptions& options);
  SimDriver(const SimDriver&) = delete;
  SimDriver& operator=(const SimDriver&) = delete;

  RobotHardware hardware() override;
  void Describe(protocol::Capabilities& capabilities) const override;
  Status Finish() override;

  const world::World& world() const { return world_; }
  const Pose2& true_pose() const { return body_.true_pose(); }
  // The odometry the drive reports (the commanded motion, as the wheels count it).
  const Pose2& odometry_pose() const { return drive_.odometry_pose(); }
  double robot_time_s() const { return drive_.robot_time_s(); }

 private:
  world::World world_;
  std::string truth_log_path_;
  Rng motion_rng_;
  Rng sonar_rng_;
  SteadyClock steady_;
  FakeClock fake_;
  ScaledClock scaled_;
  Clock* clock_;
  sim::SimSonarOptions sonar_options_;
  sim::SimRobot body_;
  sim::SimDrive drive_;
  sim::SimSonar sonar_;
};

// The simulated robot in the world named by options.world (a built-in arena or a world
// file); an unknown world is an error naming --world. Tests use it in process.
Result<std::unique_ptr<RobotDriver>> MakeSimDriver(const DriverOptions& options);

}  // namespace nxtmap::robot
