#include "server/mapping/perception_model.h"

#include <algorithm>
#include <cmath>

namespace nxtmap {

// Eq. 3.3 as reconstructed in algorithms.md "Perception model".
double ConeCertainty(double distance_m, double angle_off_axis_rad, const SonarOptions& options) {
  const double r = options.range_m;
  const double beta = options.half_angle_rad;
  const double s = 0.5 + ((r - distance_m) / r + (beta - angle_off_axis_rad) / beta) / 4.0;
  return std::clamp(s, 0.5, options.p_max);
}

// Seed Algorithm 4, lines 2-3 and 7-8; a no-echo reading is free out to R.
ConeRegion ClassifyConePoint(double distance_m, double angle_off_axis_rad,
                             const std::optional<double>& range_m, const SonarOptions& options) {
  if (angle_off_axis_rad > options.half_angle_rad) return ConeRegion::kOutside;
  if (IsNoEcho(range_m, options)) {
    return distance_m <= options.range_m ? ConeRegion::kFree : ConeRegion::kOutside;
  }
  const double surf = *range_m + options.error_m;
  const double free = *range_m - options.error_m;
  if (distance_m > surf) return ConeRegion::kOutside;
  return distance_m < free ? ConeRegion::kFree : ConeRegion::kSurface;
}

// Seed Algorithm 4, lines 9-15 with i_occ = 0.5.
double ConeLogOddsUpdate(double distance_m, double angle_off_axis_rad,
                         const std::optional<double>& range_m, const SonarOptions& options) {
  const ConeRegion region = ClassifyConePoint(distance_m, angle_off_axis_rad, range_m, options);
  if (region == ConeRegion::kOutside) return 0.0;
  const double s = ConeCertainty(distance_m, angle_off_axis_rad, options);
  const double occupied_odds = std::log(s) - std::log(1.0 - s);
  return region == ConeRegion::kSurface ? occupied_odds : -occupied_odds;
}

}  // namespace nxtmap
