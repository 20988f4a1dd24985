#pragma once
// A MoveTo carried out as rotate-translate-rotate (docs/algorithms.md, "Session flow", the robot
// client paragraph): turn to face the target, drive straight to it while polling the sonar,
// stopping short of an obstacle closer than the stop distance ("blocked"), then turn to the
// target heading. Each phase is planned from the odometry pose the previous one reached,
// so the robot ends where its odometry says the target is. Steppable: Start(), then Step()
// until it reports done, so the caller keeps the link alive while the robot moves.

#include <optional>

#include "common/pose2.h"
#include "common/result.h"
#include "protocol/messages.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/hardware/range_sensor.h"

namespace nxtmap::robot {

struct MoveOptions {
  // An obstacle closer than this (to the sonar) stops a forward travel: "blocked".
  double stop_distance_m = 0.15;
  // Consecutive pings under the stop distance needed to stop, so one spurious echo does
  // not end a move.
  int blocked_pings = 2;
  // Distances and turns smaller than these are not driven at all.
  double min_travel_m = 0.002;
  double min_turn_rad = 0.002;
  // A travel that ends (e.g. stopped by contact) this much short of its goal is blocked.
  double short_travel_tolerance_m = 0.02;
};

// The first rotation of rotate-translate-rotate from `from` to `to`: the signed turn that
// faces the target, or 0 when the target position is (nearly) where the robot is.
double TurnToFace(const Pose2& from, const Pose2& to, double min_travel_m);

class MoveExecutor {
 public:
  MoveExecutor(Drive& drive, RangeSensor& sensor, MoveOptions options);

  // Begins a move to the absolute odometry pose `target`. Fails if the drive refuses.
  Status Start(const Pose2& target);

  // Advances the move: drives the current phase, pings the sonar while travelling, starts
  // the next phase. Returns true while the move is in progress; once false, result() holds
  // the outcome. A drive or sensor failure stops the motors and is returned.
  Result<bool> Step();

  // Stops the motors now and ends the move as blocked at the pose reached (a Stop command,
  // the watchdog, a lost link).
  Status Abort();

  bool active() const { return phase_ != Phase::kIdle; }
  // The outcome of the last finished move.
  const std::optional<protocol::MoveResult>& result() const { return result_; }

 private:
  enum class Phase { kIdle, kRotateToFace, kTravel, kRotateToHeading };

  Status BeginTravel();
  Status BeginFinalTurn();
  Status Finish(protocol::MoveOutcome outcome);
  // One ping while travelling forward; true when the obstacle rule says stop.
  Result<bool> ObstacleAhead();

  Drive& drive_;
  RangeSensor& sensor_;
  MoveOptions options_;
  Phase phase_ = Phase::kIdle;
  Pose2 target_;
  Pose2 travel_start_;
  double travel_goal_m_ = 0.0;
  int close_pings_ = 0;
  std::optional<protocol::MoveResult> result_;
};

}  // namespace nxtmap::robot
