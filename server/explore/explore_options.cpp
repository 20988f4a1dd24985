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

const char* ToString(ExploreStrategy strategy) {
  return strategy == ExploreStrategy::kFrontier ? "frontier" : "seed_bfs";
}

const char* ToString(RouteOrder order) { return order == RouteOrder::kNearest ? "nearest" : "bfs"; }

const char* ToString(SweepPolicy policy) {
  return policy == SweepPolicy::kInformative ? "informative" : "full";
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
  if (!(options.min_reading_gain_m2 >= 0.0) || !std::isfinite(options.min_reading_gain_m2)) {
    return InvalidArgument("min_reading_gain_m2 must be >= 0");
  }
  if (!(options.turn_cost_m_per_rad >= 0.0) || !std::isfinite(options.turn_cost_m_per_rad)) {
    return InvalidArgument("turn_cost_m_per_rad must be >= 0");
  }
  if (options.link_tries < 1) return InvalidArgument("link_tries must be >= 1");
  if (options.retry_min_nodes < 0) return InvalidArgument("retry_min_nodes must be >= 0");
  if (!(options.arrive_within_m >= 0.0) || !std::isfinite(options.arrive_within_m)) {
    return InvalidArgument("arrive_within_m must be >= 0");
  }
  if (!(options.clearance_m >= 0.0) || !std::isfinite(options.clearance_m)) {
    return InvalidArgument("clearance_m must be >= 0");
  }
  const AreaRect region = ExplorationRegion(options);
  if (region.width_m < 0.0 || region.height_m < 0.0) {
    return InvalidArgument("leaves no exploration region (2 * border_m exceeds the area's width or height)");
  }
  return Status::Ok();
}

}  // namespace nxtmap
