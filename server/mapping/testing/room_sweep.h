#pragma once
// Test data for the beam model: the sweep a robot at `truth` would take in an empty square
// room of half-side `half_side_m` centred on the origin, each reading the nearest wall in
// the cone (searched over rays a tenth of a degree apart), reported as the NXT calibration
// has it (0.976 x true + 1.9 cm, whole centimetres), with odometry that believes `odom`.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/angle.h"
#include "common/pose2.h"
#include "common/sonar_reading.h"
#include "common/sweep_spec.h"
#include "server/mapping/beam_model.h"

namespace nxtmap::test_data {

// Distance along a ray from inside the room to its wall.
inline double RayToWall(Vec2 from, double angle_rad, double half_side_m) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  double t = std::numeric_limits<double>::infinity();
  if (c > 1e-12) t = std::min(t, (half_side_m - from.x) / c);
  if (c < -1e-12) t = std::min(t, (-half_side_m - from.x) / c);
  if (s > 1e-12) t = std::min(t, (half_side_m - from.y) / s);
  if (s < -1e-12) t = std::min(t, (-half_side_m - from.y) / s);
  return t;
}

inline std::vector<SonarReading> RoomSweep(const Pose2& truth, const Pose2& odom, double half_side_m,
                                           const BeamModelOptions& model = {}) {
  std::vector<SonarReading> readings;
  for (int i = 0; i < kSweepReadings; ++i) {
    const double turn = i * kSweepStepRad;
    const double axis = truth.theta + turn;
    double nearest = std::numeric_limits<double>::infinity();
    for (double a = -model.half_angle_rad; a <= model.half_angle_rad; a += DegToRad(0.1)) {
      nearest = std::min(nearest, RayToWall(truth.Position(), axis + a, half_side_m));
    }
    SonarReading r;
    r.odom_pose = MakePose(odom.x, odom.y, odom.theta + turn);
    const double reported = std::round((model.range_scale * nearest + model.range_offset_m) * 100.0) / 100.0;
    if (reported < model.max_range_m) r.range_m = reported;
    readings.push_back(r);
  }
  return readings;
}

}  // namespace nxtmap::test_data
