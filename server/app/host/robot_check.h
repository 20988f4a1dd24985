#pragma once
// Checking a robot before mapping (docs/gui.md 4.6 item 7, as leJOS's panel drives a robot
// by hand): one sonar reading, a turn of 90 degrees on the spot, a drive of 0.1 m straight
// ahead. Each is an ordinary robot request; the host runs them only while connected and no
// session runs, off the session log (app::RobotLink::SetLogging), since the session
// begins by setting the robot's pose.

#include <optional>
#include <string>

#include "common/angle.h"
#include "common/result.h"
#include "server/session/robot.h"

namespace nxtmap::host {

enum class RobotCheck { kPingSonar, kTurn90, kDrive10cm };

// "ping the sonar", "turn 90 degrees", "drive 0.1 m".
const char* ToString(RobotCheck check);

inline constexpr double kCheckTurnRad = DegToRad(90.0);  // counter-clockwise
inline constexpr double kCheckDrive_m = 0.1;

struct CheckResult {
  RobotCheck check = RobotCheck::kPingSonar;
  std::string text;              // for people: "sonar: 0.423 m", "turned 90 degrees: ..."
  std::optional<double> range_m;  // kPingSonar with an echo
  std::optional<Pose2> pose;      // where the robot's odometry ended (the moves)
};

// Runs `check` on `robot`; an error names the check and what failed.
Result<CheckResult> RunRobotCheck(Robot& robot, RobotCheck check);

}  // namespace nxtmap::host
