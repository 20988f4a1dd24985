#pragma once
// The robots nxtmap-robot can drive, built from the command line: the simulated robot in
// a world (robot-client/sim/, sim_driver.h) or a LEGO NXT over direct commands
// (robot-client/nxt/). The RobotDriver interface and DriverOptions are in robot_driver.h.

#include <memory>
#include <string>

#include "common/result.h"
#include "robot-client/app/robot_driver.h"
#include "robot-client/app/sim_driver.h"

namespace nxtmap::robot {

// Builds the driver named by options.driver; errors name the bad option (an unknown
// world, an NXT that does not answer).
Result<std::unique_ptr<RobotDriver>> MakeDriver(const DriverOptions& options);

// MakeSimDriver, the simulated robot alone, is in sim_driver.h.

// A LEGO NXT on options.nxt_uri: opens the stream, reads the motors, sets up the sonar.
Result<std::unique_ptr<RobotDriver>> MakeNxtDriver(const DriverOptions& options);

// "default, ..." for --help.
std::string BuiltInArenaList();

}  // namespace nxtmap::robot
