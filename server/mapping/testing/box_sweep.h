#pragma once
// Test and benchmark data (not part of the library): a sweep of kSweepReadings readings
// 15 degrees apart, the robot turning in place inside a square box of walls centred on
// the origin, ranges cast exactly along the sensor's axis (no echo beyond R).

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "common/pose2.h"
#include "common/sonar_reading.h"
#include "server/mapping/particle_set.h"
#include "server/mapping/perception_model.h"

namespace nxtmap::test_data {

inline constexpr double kBoxHalf_m = 0.45;  // walls of a 0.9 m box around the start node

// The range to the box's walls along the sensor's axis; nullopt at or beyond R.
inline std::optional<double> RangeInBox(const Pose2& sensor, const SonarOptions& sonar) {
  const double c = std::cos(sensor.theta), s = std::sin(sensor.theta);
  double t = 1e9;
  if (c > 1e-12) t = std::min(t, (kBoxHalf_m - sensor.x) / c);
  if (c < -1e-12) t = std::min(t, (-kBoxHalf_m - sensor.x) / c);
  if (s > 1e-12) t = std::min(t, (kBoxHalf_m - sensor.y) / s);
  if (s < -1e-12) t = std::min(t, (-kBoxHalf_m - sensor.y) / s);
  if (t >= sonar.range_m) return std::nullopt;
  return t;
}

// `truth` is the real pose and `odom` what the odometry reads there.
inline std::vector<SonarReading> BoxSweep(const Pose2& truth, const Pose2& odom) {
  std::vector<SonarReading> readings;
  for (int i = 0; i < kSweepReadings; ++i) {
    const double turn = i * kSweepStepRad;
    SonarReading r;
    r.bearing_rad = 0.0;
    r.odom_pose = MakePose(odom.x, odom.y, odom.theta + turn);
    r.range_m = RangeInBox(SensorPose(MakePose(truth.x, truth.y, truth.theta + turn), 0.0),
                           SonarOptions{});
    readings.push_back(r);
  }
  return readings;
}

}  // namespace nxtmap::test_data
