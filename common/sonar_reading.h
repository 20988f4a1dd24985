#pragma once
// One sonar reading as the mapping code sees it: SI units, no sentinels (docs/style.md rule 7).

#include <optional>

#include "common/pose2.h"

namespace nxtmap {

struct SonarReading {
  // The sensor's bearing relative to the robot's heading (0 for a forward-facing sensor).
  double bearing_rad = 0.0;
  // The measured range; nullopt when nothing answered (the NXT's 255, or beyond range).
  std::optional<double> range_m;
  // The robot's odometry pose when the ping was taken (a sweep turns between readings).
  Pose2 odom_pose;

  friend bool operator==(const SonarReading&, const SonarReading&) = default;
};

}  // namespace nxtmap
