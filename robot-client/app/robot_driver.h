#pragma once
// The interface of the robots nxtmap-robot can drive (robot_drivers.h builds them): a
// RobotDriver owns every part (world, generator, clock, drive, sonar, brick link) and
// lends them to the command loop as RobotHardware. Two implementations: the simulated
// robot (sim_driver.h) and a LEGO NXT over direct commands (robot_drivers.cpp).

#include <cstdint>
#include <string>

#include "common/result.h"
#include "protocol/messages.h"
#include "robot-client/app/command_loop.h"
#include "robot-client/sim/sim_options.h"

namespace nxtmap::robot {

struct DriverOptions {
  std::string driver = "sim";  // "sim" or "nxt"
  // sim
  std::string world = "default";  // a built-in arena or a world file
  std::uint64_t seed = 1;
  bool realtime = false;  // motions take real time; else as fast as possible
  double speed = 0.0;     // > 0: robot time runs this many times real time
  std::string truth_log;  // CSV written by Finish(), when set
  sim::SimOptions sim;    // the body, motion noise, speeds and sonar (a config's `sim` section)
  // nxt
  std::string nxt_uri;  // the byte stream to the brick
  std::string left_motor = "B";
  std::string right_motor = "C";
  int sonar_port = 4;  // 1..4
  double wheel_diameter_m = 0.056;
  double track_width_m = 0.12;
};

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;
  virtual RobotHardware hardware() = 0;
  // Fills in what the robot tells the server about itself (wheel, track, sonar).
  virtual void Describe(protocol::Capabilities& capabilities) const = 0;
  // Stops the motors and writes what is due at exit (the sim's truth log).
  virtual Status Finish() = 0;
};

}  // namespace nxtmap::robot
