#include "server/app/host/robot_check.h"

#include <cmath>

#include "common/angle.h"
#include "server/app/host/printf_text.h"

namespace nxtmap::host {
namespace {

Error Failed(RobotCheck check, const Error& e) {
  return MakeError(e.code, std::string("check '") + ToString(check) + "': " + e.ToString());
}

Result<CheckResult> Move(Robot& robot, RobotCheck check, double turn_rad, double ahead_m) {
  Result<Pose2> at = robot.GetPose();
  if (!at.ok()) return Failed(check, at.error());
  const Pose2 target{at->x + ahead_m * std::cos(at->theta), at->y + ahead_m * std::sin(at->theta),
                     NormaliseAngle(at->theta + turn_rad)};
  Result<RobotMoveResult> moved = robot.MoveTo(target);
  if (!moved.ok()) return Failed(check, moved.error());
  CheckResult r{check, {}, std::nullopt, moved->odom_pose};
  const Pose2& p = moved->odom_pose;
  const double travelled_m = std::hypot(p.x - at->x, p.y - at->y);
  const double turned_deg = RadToDeg(NormaliseAngle(p.theta - at->theta));
  r.text = PrintfText("%s: %s; moved %.3f m, turned %.1f degrees by odometry", ToString(check),
                  moved->outcome == MoveOutcome::kArrived ? "arrived" : "blocked by an obstacle", travelled_m,
                  turned_deg);
  return r;
}

}  // namespace

const char* ToString(RobotCheck check) {
  switch (check) {
    case RobotCheck::kPingSonar: return "ping the sonar";
    case RobotCheck::kTurn90: return "turn 90 degrees";
    case RobotCheck::kDrive10cm: return "drive 0.1 m";
  }
  return "?";
}

Result<CheckResult> RunRobotCheck(Robot& robot, RobotCheck check) {
  switch (check) {
    case RobotCheck::kPingSonar: {
      Result<std::vector<SonarReading>> readings = robot.Sweep(SweepSpec{1, 0.0});
      if (!readings.ok()) return Failed(check, readings.error());
      if (readings->empty()) return MakeError(ErrorCode::kDevice, "check 'ping the sonar': the robot sent no reading");
      CheckResult r{check, {}, readings->front().range_m, std::nullopt};
      r.text = r.range_m ? PrintfText("ping the sonar: %.3f m", *r.range_m) : std::string("ping the sonar: no echo");
      return r;
    }
    case RobotCheck::kTurn90: return Move(robot, check, kCheckTurnRad, 0.0);
    case RobotCheck::kDrive10cm: return Move(robot, check, 0.0, kCheckDrive_m);
  }
  return MakeError(ErrorCode::kInvalidArgument, "unknown robot check");
}

}  // namespace nxtmap::host
