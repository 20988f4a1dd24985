#include "server/app/eval/map_scores.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "common/angle.h"
#include "common/world/geometry.h"

namespace nxtmap::app {
namespace {

// A clear line of sight from `from` to `to`: no surface strictly between them (a hit at
// the far end, i.e. on the surface the point lies on, does not block it).
bool LineOfSight(const std::vector<world::Obstacle>& surfaces, Vec2 from, Vec2 to, double slack_m) {
  const double d = Distance(from, to);
  if (d <= slack_m) return true;
  const Vec2 delta = to - from;
  const auto hit = world::CastRay(surfaces, from, std::atan2(delta.y, delta.x), d - slack_m);
  return !hit.has_value();
}

bool SeenFromAny(const std::vector<world::Obstacle>& surfaces, const std::vector<Vec2>& viewpoints,
                 Vec2 p, double range_m, double slack_m) {
  for (const Vec2& v : viewpoints) {
    if (Distance(v, p) <= range_m && LineOfSight(surfaces, v, p, slack_m)) return true;
  }
  return false;
}

void SampleSegment(Vec2 a, Vec2 b, double step_m, std::vector<Vec2>& out) {
  const double len = Distance(a, b);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
  for (int i = 0; i <= n; ++i) out.push_back(a + (static_cast<double>(i) / n) * (b - a));
}

// Points every `step_m` along the boundary of every surface (walls included).
std::vector<Vec2> SurfacePoints(const world::World& world, double step_m) {
  std::vector<Vec2> points;
  for (const world::Obstacle& o : world::Surfaces(world)) {
    if (const auto* box = std::get_if<world::Box>(&o.shape)) {
      const Vec2 a = box->min, b{box->min.x + box->width_m, box->min.y},
                 c{box->min.x + box->width_m, box->min.y + box->height_m},
                 d{box->min.x, box->min.y + box->height_m};
      SampleSegment(a, b, step_m, points);
      SampleSegment(b, c, step_m, points);
      SampleSegment(c, d, step_m, points);
      SampleSegment(d, a, step_m, points);
    } else if (const auto* circle = std::get_if<world::Circle>(&o.shape)) {
      const int n = std::max(8, static_cast<int>(std::ceil(2 * kPi * circle->radius_m / step_m)));
      for (int i = 0; i < n; ++i) {
        const double t = 2 * kPi * i / n;
        points.push_back(circle->centre + circle->radius_m * Vec2{std::cos(t), std::sin(t)});
      }
    } else if (const auto* poly = std::get_if<world::Polygon>(&o.shape)) {
      for (std::size_t i = 0; i < poly->vertices.size(); ++i) {
        SampleSegment(poly->vertices[i], poly->vertices[(i + 1) % poly->vertices.size()], step_m,
                      points);
      }
    } else if (const auto* seg = std::get_if<world::Segment>(&o.shape)) {
      SampleSegment(seg->a, seg->b, step_m, points);
    }
  }
  return points;
}

bool InsideWalledArea(const world::World& world, Vec2 p) {
  return !world.walls || (p.x > 0 && p.y > 0 && p.x < world.width_m && p.y < world.height_m);
}

}  // namespace

std::vector<Vec2> Viewpoints(const std::vector<TrajectoryRow>& rows) {
  std::vector<Vec2> out;
  for (const TrajectoryRow& r : rows) {
    if (r.truth) out.push_back(r.truth->Position());
  }
  return out;
}

MapScores ScoreMap(const world::World& world, const RosMap& map, const std::vector<Vec2>& viewpoints,
                   const ScoreOptions& options) {
  const std::vector<world::Obstacle> surfaces = world::Surfaces(world);
  const double res = map.resolution_m();
  const double tau = options.tolerance_m;
  const bool everything_seen = viewpoints.empty();
  MapScores s;
  int occupied_good = 0, free_good = 0, seen_known = 0;
  std::vector<Vec2> occupied_centres;
  for (int iy = 0; iy < map.height(); ++iy) {
    for (int ix = 0; ix < map.width(); ++ix) {
      const Vec2 c = map.CellCentre(ix, iy);
      const CellClass cls = map.At(ix, iy);
      if (cls == CellClass::kOccupied) {
        ++s.occupied_cells;
        occupied_centres.push_back(c);
        if (world::DistanceToNearestSurface(world, c) <= tau || world::PointInsideObstacle(world, c) ||
            !InsideWalledArea(world, c)) {
          ++occupied_good;
        }
      } else if (cls == CellClass::kFree) {
        ++s.free_cells;
        if (InsideWalledArea(world, c) && !world::PointInsideObstacle(world, c) &&
            world::DistanceToNearestSurface(world, c) > 0.5 * res) {
          ++free_good;
        }
      }
      const bool seen =
          everything_seen || SeenFromAny(surfaces, viewpoints, c, options.sonar_range_m, 0.5 * res);
      if (seen) {
        ++s.seen_cells;
        if (cls != CellClass::kUnknown) ++seen_known;
      }
    }
  }
  int recalled = 0;
  int ix = 0, iy = 0;
  for (const Vec2& p : SurfacePoints(world, 0.5 * res)) {
    // Inside the map's closed area: a wall on the map's upper or right edge counts too.
    const Vec2 q{std::min(p.x, map.origin().x + map.width() * res - 1e-9),
                 std::min(p.y, map.origin().y + map.height() * res - 1e-9)};
    if (!map.WorldToCell(q, ix, iy)) continue;
    if (!everything_seen && !SeenFromAny(surfaces, viewpoints, p, options.sonar_range_m, 1e-3)) {
      continue;
    }
    ++s.visible_surface_points;
    for (const Vec2& c : occupied_centres) {
      if (Distance(c, p) <= tau) {
        ++recalled;
        break;
      }
    }
  }
  const auto ratio = [](int num, int den) {
    return den > 0 ? static_cast<double>(num) / den : 0.0;
  };
  s.occupied_precision = ratio(occupied_good, s.occupied_cells);
  s.occupied_recall = ratio(recalled, s.visible_surface_points);
  s.free_accuracy = ratio(free_good, s.free_cells);
  s.coverage = ratio(seen_known, s.seen_cells);
  return s;
}

std::optional<PathScores> ScorePath(const std::vector<TrajectoryRow>& rows) {
  PathScores p;
  double est = 0, odo = 0, est_h = 0, odo_h = 0;
  for (const TrajectoryRow& r : rows) {
    if (!r.truth) continue;
    ++p.rows_with_truth;
    const Vec2 t = r.truth->Position();
    est += std::pow(Distance(r.estimate.Position(), t), 2);
    odo += std::pow(Distance(r.odometry.Position(), t), 2);
    est_h += std::pow(AngleDiff(r.estimate.theta, r.truth->theta), 2);
    odo_h += std::pow(AngleDiff(r.odometry.theta, r.truth->theta), 2);
  }
  if (p.rows_with_truth == 0) return std::nullopt;
  const double n = p.rows_with_truth;
  p.estimate_rms_m = std::sqrt(est / n);
  p.odometry_rms_m = std::sqrt(odo / n);
  p.estimate_heading_rms_rad = std::sqrt(est_h / n);
  p.odometry_heading_rms_rad = std::sqrt(odo_h / n);
  return p;
}

nlohmann::json ToJson(const MapScores& s) {
  return {{"occupied_precision", s.occupied_precision},
          {"occupied_recall", s.occupied_recall},
          {"free_accuracy", s.free_accuracy},
          {"coverage", s.coverage},
          {"occupied_cells", s.occupied_cells},
          {"free_cells", s.free_cells},
          {"seen_cells", s.seen_cells},
          {"visible_surface_points", s.visible_surface_points}};
}

}  // namespace nxtmap::app
