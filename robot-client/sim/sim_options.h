#pragma once
// Every option of the simulated robot in one struct: the body and its motion noise
// (sim_robot.h, motion_noise.h), the drive's speeds (sim_drive.h) and the sonar
// (sim_sonar.h). nxtmap-robot --driver sim and the server's in-process simulator
// (--robot sim:WORLD) run on it; a config file's `sim` section gives it
// (sim_options_yaml.h). The defaults are the calibrated NXT's.

#include "robot-client/sim/sim_drive.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/sim/sim_sonar.h"

namespace nxtmap::sim {

struct SimOptions {
  SimRobotOptions robot;  // radius and motion noise
  SimDriveOptions drive;  // speeds and integration steps
  SimSonarOptions sonar;
  double ping_duration_s = kDefaultPingDurationS;  // robot time of one ping

  friend bool operator==(const SimOptions&, const SimOptions&) = default;
};

}  // namespace nxtmap::sim
