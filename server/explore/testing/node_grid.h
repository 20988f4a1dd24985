#pragma once
// Test support (header-only) for the route tests: explore options that place an exact grid.

#include "server/explore/explore_options.h"

namespace nxtmap::testing {

// cols x rows search nodes (odd counts) 0.3 m apart, the seed's border around them.
inline ExploreOptions NodeGrid(int cols, int rows) {
  ExploreOptions o;
  o.border_m = 0.5;
  o.spacing_m = 0.3;
  o.area.width_m = 2 * o.border_m + (cols - 1) * o.spacing_m;
  o.area.height_m = 2 * o.border_m + (rows - 1) * o.spacing_m;
  return o;
}

}  // namespace nxtmap::testing
