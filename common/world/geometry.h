#pragma once
// Geometry of the simulated world: ray casting (the sonar) and the swept disc (the robot
// body), against the surfaces of a world (world.h Surfaces(): obstacles plus walls).
// Boxes and polygons are solid; their inside is never reached from outside. Segments are
// two-sided thin walls. Everything here is exact (no sampling of space).

#include <optional>
#include <vector>

#include "common/vec2.h"
#include "common/world/world.h"

namespace nxtmap::world {

struct RayHit {
  double range_m = 0.0;  // distance from the ray's origin to `point`
  Vec2 point;
  Vec2 normal;           // unit surface normal, facing the ray's origin
  Material material = Material::kNormal;
  std::size_t surface = 0;  // index into the surfaces the ray was cast against
};

// The nearest hit of the ray from `origin` along `heading_rad` within `max_range_m`.
std::optional<RayHit> CastRay(const std::vector<Obstacle>& surfaces, Vec2 origin,
                              double heading_rad, double max_range_m);

// The world headings from `origin` toward every feature where a surface can be nearest
// to a sector-shaped cone: circle centres, the feet of perpendiculars on edges and
// segments (when they fall on them), and vertices. Casting these rays too, beside the
// cone's edges, makes the nearest surface point in a cone exact (sim_sonar.cpp).
std::vector<double> FeatureHeadings(const std::vector<Obstacle>& surfaces, Vec2 origin);

// The angle (in [0, pi/2]) between the reversed ray direction and the hit's normal:
// 0 for a ray meeting the surface head on.
double IncidenceAngle(double heading_rad, const RayHit& hit);

// How far a disc of `radius_m` centred at `from` can move along the unit direction
// `direction` (at most `distance_m`, >= 0) before it touches a surface. A disc already in
// contact that moves away, or slides along, is free; one moving further in gets 0.
double FreeTravel(const std::vector<Obstacle>& surfaces, Vec2 from, Vec2 direction,
                  double distance_m, double radius_m);

// True when a disc at `centre` overlaps any surface (touching within 1e-9 m does not count)
// or lies inside a solid obstacle.
bool DiscCollides(const std::vector<Obstacle>& surfaces, Vec2 centre, double radius_m);

// For scoring maps against the truth: is `p` inside a solid obstacle (box, circle,
// polygon)? Segments and walls have no inside.
bool PointInsideObstacle(const World& world, Vec2 p);
// The distance from `p` to the nearest surface boundary (walls included), >= 0.
double DistanceToNearestSurface(const World& world, Vec2 p);

}  // namespace nxtmap::world
