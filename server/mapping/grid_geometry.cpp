#include "server/mapping/grid_geometry.h"

#include <cmath>

#include "common/check.h"

namespace nxtmap {
namespace {

// Cells needed to cover `length_m`; a length that is a whole number of cells up to
// rounding (1.6 / 0.02 = 80.00000000000001) is not rounded up.
int CellsCovering(double length_m, double resolution_m) {
  return static_cast<int>(std::ceil(length_m / resolution_m - 1e-9));
}

}  // namespace

GridGeometry::GridGeometry(Vec2 origin, double resolution_m, int width_cells, int height_cells)
    : origin_(origin), resolution_m_(resolution_m), width_(width_cells), height_(height_cells) {
  NXTMAP_CHECK(resolution_m > 0.0, "grid resolution must be positive");
  NXTMAP_CHECK(width_cells > 0 && height_cells > 0, "grid must have cells");
}

GridGeometry GridGeometry::Centred(Vec2 centre, const GridOptions& options) {
  const int w = CellsCovering(options.width_m, options.resolution_m);
  const int h = CellsCovering(options.height_m, options.resolution_m);
  const Vec2 origin{centre.x - 0.5 * w * options.resolution_m,
                    centre.y - 0.5 * h * options.resolution_m};
  return GridGeometry(origin, options.resolution_m, w, h);
}

}  // namespace nxtmap
