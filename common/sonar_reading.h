#pragma once
// One sonar reading as the mapping code sees it: SI units, no sentinels (docs/style.md rule 7).

#include <optional>
#include <vector>

#include "common/pose2.h"

namespace nxtmap {

struct SonarReading {
  // The sensor's bearing relative to the robot's heading (0 for a forward-facing sensor).
  double bearing_rad = 0.0;
  // The measured range; nullopt when nothing answered (the NXT's 255, or beyond range).
  std::optional<double> range_m;
  // The robot's odometry pose when the ping was taken (a sweep turns between readings).
  Pose2 odom_pose;
  // The sensor gave no reading at all (every ping of it failed: an I2C error, a timeout).
  // range_m is then nullopt, and unlike a missing echo the reading says nothing about the
  // space in front of the sensor: the maps leave it out.
  bool failed = false;
  // The robot's clock when the ping was taken: seconds since the robot program started
  // (0: not known). It orders readings and times them against the robot's motion; the maps
  // do not use it.
  double robot_time_s = 0.0;
  // The echoes of the same ping after the first, nearest first, each beyond range_m (the
  // NXT's single-shot mode reports up to 8 echoes a ping, docs/nxt.md §1.7); empty when the
  // ping had one echo or none, and always empty with a sensor that reports one.
  std::vector<double> more_echoes_m = {};

  friend bool operator==(const SonarReading&, const SonarReading&) = default;
};

}  // namespace nxtmap
