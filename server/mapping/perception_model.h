#pragma once
// The sonar cone model (docs/algorithms.md "Perception model"; seed Algorithm 4 and eq. 3.3 as
// reconstructed), as pure functions of a cell's distance and angle off the acoustic axis.
// Grid mutation lives in sonar_inserter.h (docs/style.md rule 4). Inline: the inserter calls
// them for every cell of every cone.

#include <algorithm>
#include <cmath>
#include <limits>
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
// the reliable range (docs/algorithms.md: "v >= R, or the sensor's 255 'nothing'").
inline bool IsNoEcho(const std::optional<double>& range_m, const SonarOptions& options) {
  return !range_m.has_value() || *range_m >= options.range_m;
}

// Eq. 3.3 as reconstructed: s = 0.5 + ((R - distance)/R + (beta - angle)/beta) / 4, the
// certainty of a point `distance_m` from the sensor and `angle_off_axis_rad` (>= 0) off its
// axis, clamped to [0.5, p_max]. The lower clamp matters only past R (surface cells of a
// reading near R), where the raw formula would fall below 0.5 and turn surface into free.
inline double ConeCertainty(double distance_m, double angle_off_axis_rad,
                            const SonarOptions& options) {
  const double r = options.range_m;
  const double beta = options.half_angle_rad;
  const double s = 0.5 + ((r - distance_m) / r + (beta - angle_off_axis_rad) / beta) / 4.0;
  return std::clamp(s, 0.5, options.p_max);
}

// ConeCertainty with its two divisions replaced by products with precomputed reciprocals,
// for the inserter's inner loop; within a few ulp of ConeCertainty (tested).
class ConeCertaintyModel {
 public:
  explicit ConeCertaintyModel(const SonarOptions& options)
      : range_m_(options.range_m),
        half_angle_rad_(options.half_angle_rad),
        inv_range_(1.0 / options.range_m),
        inv_half_angle_(1.0 / options.half_angle_rad),
        p_max_(options.p_max) {}
  double operator()(double distance_m, double angle_off_axis_rad) const {
    const double s = 0.5 + ((range_m_ - distance_m) * inv_range_ +
                            (half_angle_rad_ - angle_off_axis_rad) * inv_half_angle_) * 0.25;
    const double at_least_half = s < 0.5 ? 0.5 : s;  // selects, so loops of it vectorise
    return at_least_half > p_max_ ? p_max_ : at_least_half;
  }

 private:
  double range_m_, half_angle_rad_, inv_range_, inv_half_angle_, p_max_;
};

// Where a point lies in a reading's cone (seed Algorithm 4, lines 7-8).
enum class ConeRegion { kOutside, kFree, kSurface };

// How far a reading's cone reaches (seed Algorithm 4, lines 2-3): a point of the cone is
// outside beyond surface_m (surf = v + e), free space nearer than free_m (free = v - e),
// surface in between. A no-echo reading is free out to R with no surface
// (docs/algorithms.md "Perception model"): surface_m = R, free_m = infinity.
struct ConeExtent {
  double surface_m;
  double free_m;
};
inline ConeExtent ReadingExtent(const std::optional<double>& range_m, const SonarOptions& options) {
  if (IsNoEcho(range_m, options)) {
    return {options.range_m, std::numeric_limits<double>::infinity()};
  }
  return {*range_m + options.error_m, *range_m - options.error_m};
}

// For a reading of `range_m` (nullopt = no echo): outside when angle > beta or
// distance > surface_m; free when distance < free_m; surface otherwise.
inline ConeRegion ClassifyConePoint(double distance_m, double angle_off_axis_rad,
                                    const std::optional<double>& range_m,
                                    const SonarOptions& options) {
  const ConeExtent extent = ReadingExtent(range_m, options);
  if (angle_off_axis_rad > options.half_angle_rad || distance_m > extent.surface_m) {
    return ConeRegion::kOutside;
  }
  return distance_m < extent.free_m ? ConeRegion::kFree : ConeRegion::kSurface;
}

// log(p_occ) - log(p_emp) for a surface point of certainty s: log(s / (1 - s)); a free
// point gets its negative (seed Algorithm 4, lines 9-15).
inline double SurfaceLogOdds(double certainty) { return std::log(certainty / (1.0 - certainty)); }

// The log-odds update of seed Algorithm 4 line 15 for one point (i_occ = 0.5, so the last
// two terms cancel): SurfaceLogOdds(s) in the surface, its negative in free space, 0
// outside the cone.
inline double ConeLogOddsUpdate(double distance_m, double angle_off_axis_rad,
                                const std::optional<double>& range_m,
                                const SonarOptions& options) {
  const ConeRegion region = ClassifyConePoint(distance_m, angle_off_axis_rad, range_m, options);
  if (region == ConeRegion::kOutside) return 0.0;
  const double odds = SurfaceLogOdds(ConeCertainty(distance_m, angle_off_axis_rad, options));
  return region == ConeRegion::kSurface ? odds : -odds;
}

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
