#include "server/session/occupied_near.h"

#include <algorithm>

#include "common/segment.h"
#include "server/session/informative_sweep.h"

namespace nxtmap {

bool OccupiedNear(const OccupancyGrid& map, Vec2 a, Vec2 b, double radius_m) {
  const GridGeometry& g = map.geometry();
  const CellIndex lo = g.WorldToCell({std::min(a.x, b.x) - radius_m, std::min(a.y, b.y) - radius_m});
  const CellIndex hi = g.WorldToCell({std::max(a.x, b.x) + radius_m, std::max(a.y, b.y) + radius_m});
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const CellIndex c{x, y};
      if (!g.Contains(c) || DistanceToSegment(g.CellCentre(c), a, b) > radius_m) continue;
      if (map.LogOdds(c) > kOccupiedLogOdds) return true;
    }
  }
  return false;
}

}  // namespace nxtmap
