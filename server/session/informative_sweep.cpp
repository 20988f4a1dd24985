#include "server/session/informative_sweep.h"

#include <algorithm>
#include <cmath>

namespace nxtmap {
namespace {

// Rays across a cone: enough that neighbouring rays stay within a cell of each other at R
// for the default sonar (40 degrees, 0.5 m, 2 cm cells would want 18; 17 keeps the centre ray).
constexpr int kRaysPerCone = 17;

double ConeGain(const OccupancyGrid& grid, Vec2 origin, double axis_rad, const SonarOptions& sonar) {
  const GridGeometry& g = grid.geometry();
  const double step_m = g.resolution_m();
  const double ray_spacing_rad = 2.0 * sonar.half_angle_rad / (kRaysPerCone - 1);
  double area_m2 = 0.0;
  for (int k = 0; k < kRaysPerCone; ++k) {
    const double a = axis_rad - sonar.half_angle_rad + k * ray_spacing_rad;
    const Vec2 dir{std::cos(a), std::sin(a)};
    for (double d = 0.5 * step_m; d < sonar.range_m; d += step_m) {
      const CellIndex c = g.WorldToCell({origin.x + d * dir.x, origin.y + d * dir.y});
      if (!g.Contains(c)) break;
      const double l = grid.LogOdds(c);
      // A sample stands for the strip step_m long and d * ray_spacing wide around it. An
      // occupied cell not yet certain counts too (a reading would confirm it); it stops the ray.
      if (std::abs(l) < kKnownLogOdds) area_m2 += step_m * d * ray_spacing_rad;
      if (l > kOccupiedLogOdds) break;
    }
  }
  return area_m2;
}

// 1 + the index of the last gain >= min_gain_m2; 0 when there is none.
int CountToLastWorthwhile(const std::vector<double>& gains, double min_gain_m2) {
  for (int i = static_cast<int>(gains.size()) - 1; i >= 0; --i) {
    if (gains[static_cast<std::size_t>(i)] >= min_gain_m2) return i + 1;
  }
  return 0;
}

}  // namespace

std::vector<double> ReadingGains(const OccupancyGrid& grid, const Pose2& pose,
                                 const SweepSpec& spec, const SonarOptions& sonar) {
  std::vector<double> gains;
  gains.reserve(static_cast<std::size_t>(std::max(spec.count, 0)));
  for (int i = 0; i < spec.count; ++i) {
    gains.push_back(ConeGain(grid, {pose.x, pose.y}, pose.theta + i * spec.step_rad, sonar));
  }
  return gains;
}

double UnknownAround(const OccupancyGrid& grid, Vec2 position, const SweepSpec& spec,
                     const SonarOptions& sonar) {
  double total = 0.0;
  for (double g : ReadingGains(grid, MakePose(position.x, position.y, 0.0), spec, sonar)) total += g;
  return total;
}

SweepSpec InformativeSweep(const OccupancyGrid& grid, const Pose2& pose, const SweepSpec& full,
                           const SonarOptions& sonar, double min_gain_m2) {
  const SweepSpec ccw = full;
  const SweepSpec cw{full.count, -full.step_rad};
  const int n_ccw = CountToLastWorthwhile(ReadingGains(grid, pose, ccw, sonar), min_gain_m2);
  const int n_cw = CountToLastWorthwhile(ReadingGains(grid, pose, cw, sonar), min_gain_m2);
  if (n_ccw == 0 && n_cw == 0) return {0, full.step_rad};
  // A direction whose readings find nothing worth reading is not taken: the other found
  // something. Of two that both find something, the shorter.
  if (n_cw == 0 || (n_ccw != 0 && n_ccw <= n_cw)) return {n_ccw, ccw.step_rad};
  return {n_cw, cw.step_rad};
}

}  // namespace nxtmap
