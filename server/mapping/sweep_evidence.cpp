#include "server/mapping/sweep_evidence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "common/check.h"
#include "server/mapping/perception_model.h"

namespace nxtmap {
namespace {

// The likelihood's sampling of a reading (docs/sensor_model.md "The sweep's likelihood"):
// arc points about two cells apart across the whole cone (a wall at an angle answers from
// the cone's edge); free points on three
// rays in the last 0.2 m before the echo, where a misplaced pose shows first, and every
// 0.15 m nearer than that.
constexpr double kArcCone = 1.0;
constexpr int kMaxArcPoints = 15;
constexpr double kFreeRayFraction = 0.5;  // the side rays at +/- half the half-angle
constexpr double kNearFreeDepth_m = 0.2;
constexpr double kNearFreeStep_m = 0.05;
constexpr double kFarFreeStep_m = 0.15;
constexpr double kFirstFreePoint_m = 0.15;

Vec2 Along(const Pose2& sensor, double angle_rad, double distance_m) {
  return {sensor.x + distance_m * std::cos(angle_rad), sensor.y + distance_m * std::sin(angle_rad)};
}

}  // namespace

Bounds SectorBounds(const Pose2& sensor, double inner_m, double outer_m, double half_angle_rad) {
  Bounds b{{sensor.x, sensor.y}, {sensor.x, sensor.y}};
  const auto include = [&](Vec2 p) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  };
  bool first = true;
  for (const double r : {inner_m, outer_m}) {
    for (const double a : {sensor.theta - half_angle_rad, sensor.theta + half_angle_rad}) {
      const Vec2 p = Along(sensor, a, r);
      if (first) b = {p, p}, first = false;
      include(p);
    }
  }
  // The sector's outer arc bulges past its corners where it crosses an axis direction.
  for (int k = -4; k <= 4; ++k) {
    const double axis = k * std::numbers::pi / 2.0;
    if (std::abs(AngleDiff(axis, sensor.theta)) <= half_angle_rad) include(Along(sensor, axis, outer_m));
  }
  return b;
}

SweepEvidence::SweepEvidence(std::span<const SonarReading> readings, const Pose2& odom_reference,
                             double cell_m, const BeamModelOptions& options)
    : options_(options), cell_m_(cell_m) {
  NXTMAP_CHECK(cell_m > 0.0, "the evidence needs a positive cell size");
  std::vector<std::pair<Pose2, std::optional<double>>> cones;
  for (const SonarReading& reading : readings) {
    if (reading.failed) continue;
    const Pose2 sensor = SensorPose(Between(odom_reference, reading.odom_pose), reading.bearing_rad);
    const bool too_near = reading.range_m.has_value() && *reading.range_m < options.max_range_m &&
                          !TrueRange(reading.range_m, options).has_value();
    if (too_near) continue;  // the sensor's own ring-down: nothing is known from it
    const std::optional<double> range = TrueRange(reading.range_m, options);
    std::vector<double> later;
    if (range.has_value()) {
      arcs_.push_back({sensor, *range, 1.0});
      for (const double echo : reading.more_echoes_m) {
        const std::optional<double> r = TrueRange(echo, options);
        if (r.has_value() && *r > *range) {
          if (options.later_echo_fraction > 0.0) arcs_.push_back({sensor, *r, options.later_echo_fraction});
          later.push_back(*r);
        }
      }
    }
    cones.emplace_back(sensor, range);
    AddPoints(sensor, range, later);
  }
  RasteriseFree(cones);
}

void SweepEvidence::RasteriseFree(
    const std::vector<std::pair<Pose2, std::optional<double>>>& cones) {
  if (cones.empty()) return;
  Bounds all{};
  bool first = true;
  for (const auto& [sensor, range] : cones) {
    const Bounds b = SectorBounds(sensor, 0.0, FreeEnd(range, options_), options_.half_angle_rad);
    if (first) {
      all = b;
      first = false;
    } else {
      all.min = {std::min(all.min.x, b.min.x), std::min(all.min.y, b.min.y)};
      all.max = {std::max(all.max.x, b.max.x), std::max(all.max.y, b.max.y)};
    }
  }
  raster_origin_ = {std::floor(all.min.x / cell_m_) * cell_m_ - cell_m_,
                    std::floor(all.min.y / cell_m_) * cell_m_ - cell_m_};
  raster_width_ = static_cast<int>(std::ceil((all.max.x - raster_origin_.x) / cell_m_)) + 2;
  raster_height_ = static_cast<int>(std::ceil((all.max.y - raster_origin_.y) / cell_m_)) + 2;
  free_.assign(static_cast<std::size_t>(raster_width_) * static_cast<std::size_t>(raster_height_),
               0.0f);
  for (const auto& [sensor, range] : cones) {
    const Bounds b = SectorBounds(sensor, 0.0, FreeEnd(range, options_), options_.half_angle_rad);
    const int i0 = std::max(0, static_cast<int>(std::floor((b.min.x - raster_origin_.x) / cell_m_)));
    const int j0 = std::max(0, static_cast<int>(std::floor((b.min.y - raster_origin_.y) / cell_m_)));
    const int i1 = std::min(raster_width_ - 1, static_cast<int>((b.max.x - raster_origin_.x) / cell_m_));
    const int j1 = std::min(raster_height_ - 1, static_cast<int>((b.max.y - raster_origin_.y) / cell_m_));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Vec2 centre{raster_origin_.x + (i + 0.5) * cell_m_, raster_origin_.y + (j + 0.5) * cell_m_};
        const ConePoint cp = ToConePoint(sensor, centre);
        const double l = FreeLogOdds(cp.distance_m, cp.angle_off_axis_rad, range, options_);
        if (l == 0.0) continue;
        free_[static_cast<std::size_t>(j) * static_cast<std::size_t>(raster_width_) +
              static_cast<std::size_t>(i)] += static_cast<float>(l);
        any_free_ = true;
      }
    }
  }
}

void SweepEvidence::AddPoints(const Pose2& sensor, const std::optional<double>& true_range_m,
                              std::span<const double> later_true_ranges_m) {
  ReadingPoints rp;
  const double beta = options_.half_angle_rad;
  // Arc points: the first echo's, then each later echo's (the likeliest of all of them
  // answers for the reading).
  rp.first_arc = points_.size();
  const auto add_arc = [&](double r) {
    const double span_rad = 2.0 * kArcCone * beta;
    const int n = std::clamp(static_cast<int>(std::ceil(span_rad * r / (2.0 * cell_m_))) + 1, 3,
                             kMaxArcPoints);
    for (int k = 0; k < n; ++k) {
      const double a = sensor.theta - kArcCone * beta + span_rad * k / (n - 1);
      points_.push_back({Along(sensor, a, r)});
    }
  };
  if (true_range_m.has_value()) {
    add_arc(*true_range_m);
    for (const double r : later_true_ranges_m) add_arc(r);
    rp.arc_weight = RangeReliability(*true_range_m, options_);
  }
  rp.arc_count = points_.size() - rp.first_arc;
  // Free points, up to where free space ends (the reliable range for no echo).
  rp.first_free = points_.size();
  const double end = true_range_m.has_value() ? FreeEnd(true_range_m, options_)
                                              : options_.reliable_range_m;
  const std::array<double, 3> rays{-kFreeRayFraction * beta, 0.0, kFreeRayFraction * beta};
  const double near_start = std::max(kFirstFreePoint_m, end - kNearFreeDepth_m);
  if (true_range_m.has_value()) {
    for (double d = end - 0.5 * kNearFreeStep_m; d >= near_start; d -= kNearFreeStep_m) {
      for (const double a : rays) points_.push_back({Along(sensor, sensor.theta + a, d)});
    }
    for (double d = kFirstFreePoint_m; d < near_start - 0.5 * kFarFreeStep_m; d += kFarFreeStep_m) {
      points_.push_back({Along(sensor, sensor.theta, d)});
    }
  } else {
    for (double d = kFirstFreePoint_m; d < end; d += kFarFreeStep_m) {
      for (const double a : rays) points_.push_back({Along(sensor, sensor.theta + a, d)});
    }
  }
  rp.free_count = points_.size() - rp.first_free;
  if (rp.free_count > 0) {
    const double kind = true_range_m.has_value() ? 1.0 : options_.no_echo_free_fraction;
    rp.free_weight = kind / static_cast<double>(rp.free_count);
  }
  if (rp.arc_count > 0 || rp.free_count > 0) reading_points_.push_back(rp);
}

}  // namespace nxtmap
