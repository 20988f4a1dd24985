#pragma once
// A scripted fake Robot for the session tests: a world of wall segments, perfect motion
// and perfect ray-cast ranges, answered synchronously. It keeps its true pose and an
// odometry frame that SetPose re-anchors, logs every request, and can be told to fail a
// given request. Test-only (linked into session_test).

#include <optional>
#include <set>
#include <vector>

#include "common/pose2.h"
#include "common/result.h"
#include "common/vec2.h"
#include "server/session/robot.h"

namespace nxtmap::testing {

struct Segment {
  Vec2 a;
  Vec2 b;
};

// The distance along the ray from `origin` at `heading_rad` to the nearest segment, if any.
std::optional<double> CastRay(const std::vector<Segment>& walls, Vec2 origin, double heading_rad);

// A square room of side `side_m` centred on the origin.
std::vector<Segment> SquareRoom(double side_m);

enum class RequestKind { kMoveTo, kGetPose, kSetPose, kSweep };

struct Request {
  RequestKind kind = RequestKind::kGetPose;
  Pose2 pose;  // MoveTo's target or SetPose's pose, in the robot's odometry frame
  std::optional<MoveOutcome> outcome;  // MoveTo's answer
};

struct ScriptedRobotOptions {
  // The sonar answers up to this range (the NXT's 2.55 m); beyond it there is no echo.
  double max_range_m = 2.55;
  // A move stops this far short of the first wall segment on its straight path.
  double stop_distance_m = 0.1;
  // When set, request number `fail_at` (0-based, counting every request) returns `error`.
  std::optional<int> fail_at;
  Error error = MakeError(ErrorCode::kTimeout, "no reply from the robot");
  // MoveTo requests (0-based request numbers) that report kBlocked without moving.
  std::set<int> blocked_at;
  // True: a sweep turns back to where it began (Between(start, end) is the identity).
  // False: it stays at the last reading's heading.
  bool sweep_returns = true;
};

class ScriptedRobot : public Robot {
 public:
  ScriptedRobot(std::vector<Segment> walls, const Pose2& true_start,
                ScriptedRobotOptions options = {});

  Result<RobotMoveResult> MoveTo(const Pose2& target) override;
  Result<Pose2> GetPose() override;
  Status SetPose(const Pose2& pose) override;
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override;

  const std::vector<Request>& requests() const { return requests_; }
  const Pose2& true_pose() const { return true_pose_; }
  Pose2 OdomPose() const { return Compose(odom_from_true_, true_pose_); }

 private:
  // Logs the request; the scripted error when it is the one to fail.
  std::optional<Error> Record(RequestKind kind, const Pose2& pose);

  std::vector<Segment> walls_;
  ScriptedRobotOptions options_;
  Pose2 true_pose_;
  Pose2 odom_from_true_;  // odometry pose = odom_from_true_ (+) true pose
  std::vector<Request> requests_;
};

}  // namespace nxtmap::testing
