#pragma once
// The nearest point of a line segment, for the world's exact geometry and the maps' strips.

#include <algorithm>

#include "common/vec2.h"

namespace nxtmap {

// The point of segment [a, b] closest to p (a when the segment has no length).
inline Vec2 ClosestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double len2 = Dot(e, e);
  const double u = len2 > 0.0 ? std::clamp(Dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return a + u * e;
}

inline double DistanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  return Distance(p, ClosestOnSegment(p, a, b));
}

}  // namespace nxtmap
