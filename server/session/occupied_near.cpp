#include "server/session/corridor_view.h"

#include <algorithm>
#include <cmath>

#include "server/session/informative_sweep.h"

namespace nxtmap {
namespace {

double DistanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
  return Norm(p - Vec2{a.x + t * ab.x, a.y + t * ab.y});
}

}  // namespace

CorridorView ViewCorridor(const OccupancyGrid& map, Vec2 a, Vec2 b, double half_width_m) {
  const GridGeometry& g = map.geometry();
  // The strip's bounding box in cells; cells outside the grid count as unknown.
  const CellIndex lo =
      g.WorldToCell({std::min(a.x, b.x) - half_width_m, std::min(a.y, b.y) - half_width_m});
  const CellIndex hi =
      g.WorldToCell({std::max(a.x, b.x) + half_width_m, std::max(a.y, b.y) + half_width_m});
  CorridorView view;
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const CellIndex c{x, y};
      if (DistanceToSegment(g.CellCentre(c), a, b) > half_width_m) continue;
      const double l = g.Contains(c) ? map.LogOdds(c) : 0.0;
      if (l > kOccupiedLogOdds) {
        ++view.occupied;
      } else if (l < -kKnownLogOdds) {
        ++view.free;
      } else {
        ++view.unknown;
      }
    }
  }
  return view;
}

}  // namespace nxtmap
