#include "server/mapping/sonar_inserter.h"

#include <algorithm>
#include <cmath>

#include "common/angle.h"

namespace nxtmap {
namespace {

struct Box {
  double min_x, min_y, max_x, max_y;
  void Add(double x, double y) {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
};

// The axis-aligned bounding box of the sector of radius `radius_m` and half-angle
// `half_angle_rad` around the sensor's axis: the apex, both arc ends, and the arc's
// extremes where it crosses a coordinate axis direction.
Box SectorBox(const Pose2& sensor, double radius_m, double half_angle_rad) {
  Box box{sensor.x, sensor.y, sensor.x, sensor.y};
  if (half_angle_rad >= kPi) {
    box.Add(sensor.x - radius_m, sensor.y - radius_m);
    box.Add(sensor.x + radius_m, sensor.y + radius_m);
    return box;
  }
  for (double a : {sensor.theta - half_angle_rad, sensor.theta + half_angle_rad}) {
    box.Add(sensor.x + radius_m * std::cos(a), sensor.y + radius_m * std::sin(a));
  }
  for (int k = 0; k < 4; ++k) {
    const double direction = k * 0.5 * kPi;
    if (std::abs(AngleDiff(direction, sensor.theta)) <= half_angle_rad) {
      box.Add(sensor.x + radius_m * std::cos(direction), sensor.y + radius_m * std::sin(direction));
    }
  }
  return box;
}

}  // namespace

// Seed Algorithm 4 (algorithms.md "Perception model") restricted to the cells that can be
// in the cone: a cell outside the sector's bounding box has ConeRegion::kOutside, so
// skipping it changes nothing. Each visited cell gets exactly the seed loop's computation
// (ToConePoint, ConeLogOddsUpdate), so the result equals the whole-grid loop.
void InsertReading(OccupancyGrid& grid, const Pose2& sensor_pose,
                   const std::optional<double>& range_m, const SonarOptions& options) {
  const bool no_echo = IsNoEcho(range_m, options);
  const double radius_m = no_echo ? options.range_m : *range_m + options.error_m;
  if (!(radius_m >= 0.0)) return;
  const GridGeometry& geometry = grid.geometry();
  // Slack so that rounding in the box never drops a cell centre on its edge.
  const double slack_m = 1e-9 + 1e-12 * radius_m;
  const Box box = SectorBox(sensor_pose, radius_m + slack_m, options.half_angle_rad);
  const CellIndex lo = geometry.WorldToCell({box.min_x - slack_m, box.min_y - slack_m});
  const CellIndex hi = geometry.WorldToCell({box.max_x + slack_m, box.max_y + slack_m});
  const int x0 = std::max(lo.x, 0), y0 = std::max(lo.y, 0);
  const int x1 = std::min(hi.x, geometry.width() - 1), y1 = std::min(hi.y, geometry.height() - 1);
  if (x0 > x1 || y0 > y1) return;

  // Cheap conservative rejections before the exact test: beyond the radius, or (for a cone
  // narrower than a half-plane) behind the sensor or clearly outside the half-angle.
  const double radius_sq = radius_m * radius_m * (1.0 + 1e-12) + 1e-18;
  const bool narrow = options.half_angle_rad < DegToRad(80.0);
  const double axis_x = std::cos(sensor_pose.theta), axis_y = std::sin(sensor_pose.theta);
  const double tan_beta = narrow ? std::tan(options.half_angle_rad) * (1.0 + 1e-9) : 0.0;
  const std::optional<double> reading = no_echo ? std::nullopt : range_m;

  constexpr int kTile = OccupancyGrid::kTileSize;
  for (int ty = y0 >> OccupancyGrid::kTileBits; ty <= y1 >> OccupancyGrid::kTileBits; ++ty) {
    for (int tx = x0 >> OccupancyGrid::kTileBits; tx <= x1 >> OccupancyGrid::kTileBits; ++tx) {
      OccupancyGrid::Tile* tile = nullptr;  // made writable on the first cell in the cone
      const int cy0 = std::max(y0, ty * kTile), cy1 = std::min(y1, ty * kTile + kTile - 1);
      const int cx0 = std::max(x0, tx * kTile), cx1 = std::min(x1, tx * kTile + kTile - 1);
      for (int y = cy0; y <= cy1; ++y) {
        for (int x = cx0; x <= cx1; ++x) {
          const CellIndex cell{x, y};
          const Vec2 centre = geometry.CellCentre(cell);
          const double dx = centre.x - sensor_pose.x, dy = centre.y - sensor_pose.y;
          if (dx * dx + dy * dy > radius_sq) continue;
          if (narrow) {
            const double along = dx * axis_x + dy * axis_y;
            const double across = std::abs(dy * axis_x - dx * axis_y);
            if (along < 0.0 || across > along * tan_beta + 1e-12) continue;
          }
          const ConePoint p = ToConePoint(sensor_pose, centre);
          const ConeRegion region =
              ClassifyConePoint(p.distance_m, p.angle_off_axis_rad, reading, options);
          if (region == ConeRegion::kOutside) continue;
          if (tile == nullptr) tile = &grid.MutableTile(OccupancyGrid::TileOf(cell));
          OccupancyGrid::AddToCell(
              *tile, cell, ConeLogOddsUpdate(p.distance_m, p.angle_off_axis_rad, reading, options));
        }
      }
    }
  }
}

}  // namespace nxtmap
