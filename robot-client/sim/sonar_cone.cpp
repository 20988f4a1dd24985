#include "robot-client/sim/sonar_cone.h"

#include <algorithm>
#include <cmath>

#include "common/angle.h"

namespace nxtmap::sim {

std::vector<ConeRayHit> CastCone(const std::vector<world::Obstacle>& surfaces,
                                 const Pose2& sensor, double half_angle_rad, int rays,
                                 double max_range_m) {
  std::vector<double> offsets;
  const int n = std::max(rays, 1);
  for (int i = 0; i < n; ++i) {
    offsets.push_back(n == 1 ? 0.0 : -half_angle_rad + 2.0 * half_angle_rad * i / (n - 1));
  }
  for (double heading : world::FeatureHeadings(surfaces, sensor.Position())) {
    const double offset = AngleDiff(heading, sensor.theta);
    if (std::abs(offset) <= half_angle_rad) offsets.push_back(offset);
  }
  std::vector<ConeRayHit> hits;
  for (double offset : offsets) {
    const double heading = sensor.theta + offset;
    const auto hit = world::CastRay(surfaces, sensor.Position(), heading, max_range_m);
    if (!hit) continue;
    hits.push_back({*hit, offset, world::IncidenceAngle(heading, *hit)});
  }
  return hits;
}

}  // namespace nxtmap::sim
