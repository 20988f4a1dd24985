#pragma once
// Test support (header-only) for the tests that plan from a map: painting the best map.

#include <cmath>

#include "common/vec2.h"
#include "server/mapping/occupancy_grid.h"

namespace nxtmap::testing {

// Every cell of `map` whose centre lies within `radius_m` of `centre` set to `log_odds`.
inline void PaintDisc(OccupancyGrid& map, Vec2 centre, double radius_m, double log_odds) {
  const GridGeometry& g = map.geometry();
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Vec2 c = g.CellCentre({x, y});
      if (std::hypot(c.x - centre.x, c.y - centre.y) <= radius_m) map.SetLogOdds({x, y}, log_odds);
    }
  }
}

}  // namespace nxtmap::testing
