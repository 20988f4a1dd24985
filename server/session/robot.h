#pragma once
// The robot as the session flow sees it (docs/algorithms.md "Session flow"): four blocking
// requests. Two real implementations: over the nxtmap protocol (server/app/) and a
// replay of a recorded session; tests add scripted fakes. All poses are in the robot's
// odometry frame, which the session re-synchronises with SetPose after every sweep.

#include <vector>

#include "common/pose2.h"
#include "common/result.h"
#include "common/sonar_reading.h"
#include "common/sweep_spec.h"

namespace nxtmap {

enum class MoveOutcome { kArrived, kBlocked };

struct RobotMoveResult {
  MoveOutcome outcome = MoveOutcome::kArrived;
  Pose2 odom_pose;  // where the robot stopped, by its odometry
};

class Robot {
 public:
  virtual ~Robot() = default;
  // Rotate-translate-rotate to `target`; kBlocked when an obstacle stopped it short.
  virtual Result<RobotMoveResult> MoveTo(const Pose2& target) = 0;
  virtual Result<Pose2> GetPose() = 0;
  virtual Status SetPose(const Pose2& pose) = 0;
  // `count` readings, turning in place by `step_rad` between them; each reading carries
  // its bearing and the odometry pose it was taken from.
  virtual Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) = 0;
};

}  // namespace nxtmap
