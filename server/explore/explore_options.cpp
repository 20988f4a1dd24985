#include "server/explore/explore_options.h"

#include <cmath>

namespace nxtmap {

AreaRect ExplorationRegion(const ExploreOptions& options) {
  AreaRect region = options.area;
  region.width_m -= 2.0 * options.border_m;
  region.height_m -= 2.0 * options.border_m;
  return region;
}

double NodesPerHalfSide(double half_extent_m, double spacing_m) {
  constexpr double kSlack = 1e-9;
  return std::floor(half_extent_m / spacing_m + kSlack);
}

double SearchNodeCount(const ExploreOptions& options) {
  const AreaRect region = ExplorationRegion(options);
  return (2.0 * NodesPerHalfSide(0.5 * region.width_m, options.spacing_m) + 1.0) *
         (2.0 * NodesPerHalfSide(0.5 * region.height_m, options.spacing_m) + 1.0);
}

Status ValidateExploreOptions(const ExploreOptions& options) {
  if (!std::isfinite(options.area.centre.x) || !std::isfinite(options.area.centre.y)) {
    return InvalidArgument("area centre must be finite");
  }
  if (!(options.area.width_m > 0.0) || !(options.area.height_m > 0.0) ||
      !std::isfinite(options.area.width_m) || !std::isfinite(options.area.height_m)) {
    return InvalidArgument("area width and height must be > 0");
  }
  if (!(options.border_m >= 0.0) || !std::isfinite(options.border_m)) {
    return InvalidArgument("border_m must be >= 0");
  }
  if (!(options.spacing_m > 0.0) || !std::isfinite(options.spacing_m)) {
    return InvalidArgument("spacing_m must be > 0");
  }
  const AreaRect region = ExplorationRegion(options);
  if (region.width_m < 0.0 || region.height_m < 0.0) {
    return InvalidArgument("leaves no exploration region (2 * border_m exceeds the area's width or height)");
  }
  return Status::Ok();
}

}  // namespace nxtmap
