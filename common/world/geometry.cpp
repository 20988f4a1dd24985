// Exact ray and swept-disc geometry against boxes, circles, polygons and segments.
#include "common/world/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/segment.h"

namespace nxtmap::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A disc within this of a surface is touching it (rounding after a stop at contact).
constexpr double kContactTolerance_m = 1e-9;
// A stop at contact is placed this far short of it, so the body never penetrates.
constexpr double kContactBackoff_m = 1e-9;
// Below this |cross product| a ray is parallel to a segment.
constexpr double kParallel = 1e-15;

Vec2 Perp(Vec2 v) { return {-v.y, v.x}; }
Vec2 Unit(Vec2 v) {
  const double n = Norm(v);
  return n > 0.0 ? (1.0 / n) * v : Vec2{};
}

// Calls edge(a, b) for every straight edge of `o` and circle(c, r) for a circle.
template <typename EdgeFn, typename CircleFn>
void ForEachPrimitive(const Obstacle& o, EdgeFn&& edge, CircleFn&& circle) {
  if (const auto* box = std::get_if<Box>(&o.shape)) {
    const Vec2 p0 = box->min, p1 = {box->min.x + box->width_m, box->min.y};
    const Vec2 p2 = {p1.x, box->min.y + box->height_m}, p3 = {box->min.x, p2.y};
    edge(p0, p1);
    edge(p1, p2);
    edge(p2, p3);
    edge(p3, p0);
  } else if (const auto* c = std::get_if<Circle>(&o.shape)) {
    circle(c->centre, c->radius_m);
  } else if (const auto* poly = std::get_if<Polygon>(&o.shape)) {
    const auto& v = poly->vertices;
    for (std::size_t i = 0; i < v.size(); ++i) edge(v[i], v[(i + 1) % v.size()]);
  } else if (const auto* s = std::get_if<Segment>(&o.shape)) {
    edge(s->a, s->b);
  }
}

// Ray o + t d (d unit) against segment [a, b]: the smallest t >= 0, or infinity.
double RaySegment(Vec2 o, Vec2 d, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double denom = Cross(d, e);
  if (std::abs(denom) < kParallel) return kInf;
  const Vec2 ao = a - o;
  const double t = Cross(ao, e) / denom;
  const double u = Cross(ao, d) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return kInf;
  return t;
}

// Ray o + t d (d unit) from outside a circle: the entry t >= 0, or infinity.
double RayCircle(Vec2 o, Vec2 d, Vec2 c, double r) {
  const Vec2 f = o - c;
  const double b = Dot(f, d);
  const double cc = Dot(f, f) - r * r;
  if (cc < 0.0) return kInf;  // inside: no entry
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

// First contact of a disc of radius r moving from o along unit d with the capsule of
// [a, b] (the segment inflated by r): 0 when touching and moving in, infinity when never.
double DiscSegment(Vec2 o, Vec2 d, Vec2 a, Vec2 b, double r) {
  const Vec2 q = ClosestOnSegment(o, a, b);
  if (Distance(o, q) <= r + kContactTolerance_m) {
    return Dot(d, o - q) < -1e-12 ? 0.0 : kInf;  // the capsule is convex: away stays away
  }
  const Vec2 n = r * Unit(Perp(b - a));
  return std::min({RayCircle(o, d, a, r), RayCircle(o, d, b, r), RaySegment(o, d, a + n, b + n),
                   RaySegment(o, d, a - n, b - n)});
}

double DiscCircle(Vec2 o, Vec2 d, Vec2 c, double radius, double r) {
  if (Distance(o, c) <= radius + r + kContactTolerance_m) {
    return Dot(d, o - c) < -1e-12 ? 0.0 : kInf;
  }
  return RayCircle(o, d, c, radius + r);
}

bool PointInPolygon(Vec2 p, const std::vector<Vec2>& v) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x) {
      inside = !inside;
    }
  }
  return inside;
}

bool InsideSolid(const Obstacle& o, Vec2 p) {
  if (const auto* box = std::get_if<Box>(&o.shape)) {
    return p.x > box->min.x && p.x < box->min.x + box->width_m && p.y > box->min.y &&
           p.y < box->min.y + box->height_m;
  }
  if (const auto* c = std::get_if<Circle>(&o.shape)) return Distance(p, c->centre) < c->radius_m;
  if (const auto* poly = std::get_if<Polygon>(&o.shape)) return PointInPolygon(p, poly->vertices);
  return false;
}

double BoundaryDistance(const Obstacle& o, Vec2 p) {
  double best = kInf;
  ForEachPrimitive(
      o, [&](Vec2 a, Vec2 b) { best = std::min(best, DistanceToSegment(p, a, b)); },
      [&](Vec2 c, double r) { best = std::min(best, std::abs(Distance(p, c) - r)); });
  return best;
}

}  // namespace

std::optional<RayHit> CastRay(const std::vector<Obstacle>& surfaces, Vec2 origin,
                              double heading_rad, double max_range_m) {
  const Vec2 d{std::cos(heading_rad), std::sin(heading_rad)};
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const Obstacle& o = surfaces[i];
    auto consider = [&](double t, Vec2 normal) {
      if (t > max_range_m || (best && t >= best->range_m)) return;
      if (Dot(normal, d) > 0.0) normal = -1.0 * normal;
      best = RayHit{t, origin + t * d, normal, o.material, i};
    };
    ForEachPrimitive(
        o,
        [&](Vec2 a, Vec2 b) {
          const double t = RaySegment(origin, d, a, b);
          if (t < kInf) consider(t, Unit(Perp(b - a)));
        },
        [&](Vec2 c, double r) {
          const double t = RayCircle(origin, d, c, r);
          if (t < kInf) consider(t, Unit(origin + t * d - c));
        });
  }
  return best;
}

std::vector<double> FeatureHeadings(const std::vector<Obstacle>& surfaces, Vec2 origin) {
  std::vector<double> out;
  auto toward = [&](Vec2 p) {
    const Vec2 d = p - origin;
    if (Norm(d) > 0.0) out.push_back(std::atan2(d.y, d.x));
  };
  for (const Obstacle& o : surfaces) {
    ForEachPrimitive(
        o,
        [&](Vec2 a, Vec2 b) {
          toward(a);
          toward(b);
          toward(ClosestOnSegment(origin, a, b));
        },
        [&](Vec2 c, double) { toward(c); });
  }
  return out;
}

double IncidenceAngle(double heading_rad, const RayHit& hit) {
  const Vec2 back{-std::cos(heading_rad), -std::sin(heading_rad)};
  return std::acos(std::clamp(std::abs(Dot(back, hit.normal)), 0.0, 1.0));
}

double FreeTravel(const std::vector<Obstacle>& surfaces, Vec2 from, Vec2 direction,
                  double distance_m, double radius_m) {
  const Vec2 d = Unit(direction);
  double best = distance_m;
  for (const Obstacle& o : surfaces) {
    ForEachPrimitive(
        o, [&](Vec2 a, Vec2 b) { best = std::min(best, DiscSegment(from, d, a, b, radius_m)); },
        [&](Vec2 c, double r) { best = std::min(best, DiscCircle(from, d, c, r, radius_m)); });
  }
  if (best < distance_m) best = std::max(0.0, best - kContactBackoff_m);
  return best;
}

bool DiscCollides(const std::vector<Obstacle>& surfaces, Vec2 centre, double radius_m) {
  for (const Obstacle& o : surfaces) {
    if (InsideSolid(o, centre)) return true;
    if (BoundaryDistance(o, centre) < radius_m - kContactTolerance_m) return true;
  }
  return false;
}

bool PointInsideObstacle(const World& world, Vec2 p) {
  return std::any_of(world.obstacles.begin(), world.obstacles.end(),
                     [&](const Obstacle& o) { return InsideSolid(o, p); });
}

double DistanceToNearestSurface(const World& world, Vec2 p) {
  double best = kInf;
  for (const Obstacle& o : Surfaces(world)) best = std::min(best, BoundaryDistance(o, p));
  return best;
}

}  // namespace nxtmap::world
