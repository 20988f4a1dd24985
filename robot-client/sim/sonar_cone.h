#pragma once
// The rays a simulated sonar casts across its cone, shared by both sonar models
// (seed_sonar_model.h, nxt_sonar_model.h): rays spread evenly from edge to edge, plus one
// toward every surface feature inside the cone (geometry.h FeatureHeadings), so that the
// nearest surface point in the cone is found exactly. Pure geometry, no draws.

#include <vector>

#include "common/pose2.h"
#include "common/world/geometry.h"

namespace nxtmap::sim {

struct ConeRayHit {
  world::RayHit hit;
  double offset_rad = 0.0;  // the ray's angle off the acoustic axis
  double incidence_rad = 0.0;  // geometry.h IncidenceAngle of the ray at the hit
};

// Every ray's hit within `max_range_m` (rays that meet nothing are left out), in the order
// the rays were cast: the `rays` even ones first (one on the axis when rays == 1), then
// the feature rays.
std::vector<ConeRayHit> CastCone(const std::vector<world::Obstacle>& surfaces,
                                 const Pose2& sensor, double half_angle_rad, int rays,
                                 double max_range_m);

}  // namespace nxtmap::sim
