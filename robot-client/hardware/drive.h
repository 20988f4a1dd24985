#pragma once
// A differential drive as the robot's command loop sees it. Two implementations: the
// NXT over direct commands (robot-client/nxt/) and the simulated robot (robot-client/sim/).
// Motions are started, then advanced by Update() until done, so the loop can poll the
// sonar and the link while the robot moves.

#include <cstdint>

#include "common/pose2.h"
#include "common/result.h"

namespace nxtmap::robot {

// The wheel motors' rotation counts in whole degrees, from a zero the drive keeps for its
// whole life (never reset between motions), positive for a wheel turning the robot
// forwards (protocol/README.md TACHO_REPORT).
struct WheelCounts {
  std::int32_t left_deg = 0;
  std::int32_t right_deg = 0;
  friend bool operator==(const WheelCounts&, const WheelCounts&) = default;
};

class Drive {
 public:
  virtual ~Drive() = default;
  // Turn in place by `angle_rad` (positive: counter-clockwise). Returns at once.
  virtual Status StartRotate(double angle_rad) = 0;
  // Drive straight by `distance_m` (negative: backwards). Returns at once.
  virtual Status StartTravel(double distance_m) = 0;
  // Advances the current motion to the present time; true while it is still in progress.
  virtual Result<bool> Update() = 0;
  // Stops the motors now (also used by the watchdog); the odometry keeps what was driven.
  virtual Status Stop() = 0;
  // The odometry pose (dead reckoning from the wheels).
  virtual Result<Pose2> OdometryPose() = 0;
  virtual Status SetOdometryPose(const Pose2& pose) = 0;
  // The wheels' rotation counts now (WheelCounts). A drive that cannot count its wheels
  // answers kUnsupported, as this default does; the robot then reports none.
  virtual Result<WheelCounts> WheelRotationCounts() {
    return MakeError(ErrorCode::kUnsupported, "this drive does not count its wheels' rotations");
  }
};

}  // namespace nxtmap::robot
