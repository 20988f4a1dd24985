#pragma once
// The sonar cone model (algorithms.md "Perception model"; seed Algorithm 4 and eq. 3.3 as
// reconstructed), as pure functions of a cell's distance and angle off the acoustic axis.
// Grid mutation lives in sonar_inserter.h (style.md rule 4).

#include <cmath>
#include <optional>

#include "common/angle.h"
#include "common/pose2.h"
#include "common/vec2.h"

namespace nxtmap {

// The NXT sonar as the seed measured it (seed 3.2).
struct SonarOptions {
  double range_m = 0.5;                       // R: maximum reliable range
  double half_angle_rad = DegToRad(20.0);     // beta: half the cone angle
  double error_m = 0.05;                      // e: measurement error margin (+/-)
  double p_max = 0.98;                        // clamp of eq. 3.3, < 1 keeps log() finite
};

// A reading says nothing about obstacles when there is no echo or the echo is at or beyond
// the reliable range (algorithms.md: "v >= R, or the sensor's 255 'nothing'").
inline bool IsNoEcho(const std::optional<double>& range_m, const SonarOptions& options) {
  return !range_m.has_value() || *range_m >= options.range_m;
}

// Eq. 3.3 as reconstructed: s = 0.5 + ((R - distance)/R + (beta - angle)/beta) / 4, the
// certainty of a point `distance_m` from the sensor and `angle_off_axis_rad` (>= 0) off its
// axis, clamped to [0.5, p_max]. The lower clamp matters only past R (surface cells of a
// reading near R), where the raw formula would fall below 0.5 and turn surface into free.
double ConeCertainty(double distance_m, double angle_off_axis_rad, const SonarOptions& options);

// Where a point lies in a reading's cone (seed Algorithm 4, lines 7-8).
enum class ConeRegion { kOutside, kFree, kSurface };

// For a reading of `range_m` (nullopt = no echo): outside when angle > beta or
// distance > v + e; free when distance < v - e; surface otherwise. A no-echo reading has
// free space out to R and no surface (algorithms.md "Perception model").
ConeRegion ClassifyConePoint(double distance_m, double angle_off_axis_rad,
                             const std::optional<double>& range_m, const SonarOptions& options);

// The log-odds update of seed Algorithm 4 line 15 for one point (i_occ = 0.5, so the last
// two terms cancel): log(s) - log(1 - s) in the surface, log(1 - s) - log(s) in free space,
// 0 outside the cone.
double ConeLogOddsUpdate(double distance_m, double angle_off_axis_rad,
                         const std::optional<double>& range_m, const SonarOptions& options);

// A point as the sensor sees it: its distance from the sensor and its unsigned angle off
// the acoustic axis, in [0, pi] (seed Algorithm 4, lines 5-6).
struct ConePoint {
  double distance_m = 0.0;
  double angle_off_axis_rad = 0.0;
};
inline ConePoint ToConePoint(const Pose2& sensor_pose, Vec2 point) {
  const double dx = point.x - sensor_pose.x;
  const double dy = point.y - sensor_pose.y;
  return {std::sqrt(dx * dx + dy * dy),
          std::abs(AngleDiff(std::atan2(dy, dx), sensor_pose.theta))};
}

// The pose of a sensor mounted at the robot's centre, turned by `bearing_rad` from the
// robot's heading: robot_pose (+) (0, 0, bearing).
inline Pose2 SensorPose(const Pose2& robot_pose, double bearing_rad) {
  return MakePose(robot_pose.x, robot_pose.y, robot_pose.theta + bearing_rad);
}

}  // namespace nxtmap
