#pragma once
// One sweep's evidence in the sweep's own frame (docs/sensor_model.md "The beam model"), made
// once and then placed into every map at that map's pose. A sweep turns in place, so its
// readings differ only in their bearing; what they say about free space is the same raster
// for every map, only rotated and shifted, and is computed here once rather than once per
// map. Three parts:
//   - the free raster: the sum of every reading's FreeLogOdds, on a square of cells of the
//     map's resolution in the sweep frame;
//   - the arcs: each echo's sensor pose and true range (and the later echoes'), which the
//     arc model places per map, since how an arc's evidence is shared depends on the map;
//   - the likelihood points: a sparse set of points on the arcs and in the free space just
//     before them, against which a map and a pose are scored (sweep_likelihood.h).
// The sweep frame is the odometry frame at `odom_reference`: a reading taken at odometry
// pose q lies at Between(odom_reference, q) (+) (0, 0, bearing) in it, and a map whose pose
// is P places the sweep at P (+) that.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "common/pose2.h"
#include "common/sonar_reading.h"
#include "common/vec2.h"
#include "server/mapping/beam_model.h"

namespace nxtmap {

struct EvidenceArc {
  Pose2 sensor_pose;      // in the sweep frame
  double true_range_m;    // the echo's true range (TrueRange)
  double weight;          // 1 for a first echo, later_echo_fraction for a later one
};

// A point the sweep's likelihood is evaluated at, in the sweep frame.
struct LikelihoodPoint {
  Vec2 position;
};

// The points of one reading: its arc points (the echo came from the likeliest of them) and
// its free points (each should be free), with the weights the likelihood gives them.
struct ReadingPoints {
  std::size_t first_arc = 0, arc_count = 0;
  std::size_t first_free = 0, free_count = 0;
  double arc_weight = 0.0;   // 0: no echo (free points only)
  double free_weight = 0.0;  // per free point
};

// The axis-aligned box around the sector of radii [inner_m, outer_m] and half-angle
// `half_angle_rad` about `sensor`'s axis.
struct Bounds {
  Vec2 min, max;
};
Bounds SectorBounds(const Pose2& sensor, double inner_m, double outer_m, double half_angle_rad);

class SweepEvidence {
 public:
  // `readings` are the sweep's usable readings (failed ones left out), `odom_reference` the
  // maps' odometry reference, `cell_m` the maps' resolution.
  SweepEvidence(std::span<const SonarReading> readings, const Pose2& odom_reference,
                double cell_m, const BeamModelOptions& options);

  // The free raster: cell (i, j) covers [origin + i * cell, origin + (i + 1) * cell) in x
  // (and j in y) of the sweep frame; 0 where no reading says anything.
  Vec2 raster_origin() const { return raster_origin_; }
  int raster_width() const { return raster_width_; }
  int raster_height() const { return raster_height_; }
  double cell_m() const { return cell_m_; }
  float FreeAt(int i, int j) const {
    return free_[static_cast<std::size_t>(j) * static_cast<std::size_t>(raster_width_) +
                 static_cast<std::size_t>(i)];
  }

  const std::vector<EvidenceArc>& arcs() const { return arcs_; }
  const std::vector<LikelihoodPoint>& points() const { return points_; }
  const std::vector<ReadingPoints>& reading_points() const { return reading_points_; }
  const BeamModelOptions& options() const { return options_; }
  // True when no reading says anything (every one failed, or out of range both ways).
  bool empty() const { return arcs_.empty() && !any_free_; }

 private:
  void RasteriseFree(const std::vector<std::pair<Pose2, std::optional<double>>>& cones);
  void AddPoints(const Pose2& sensor, const std::optional<double>& true_range_m,
                 std::span<const double> later_true_ranges_m);

  BeamModelOptions options_;
  double cell_m_;
  Vec2 raster_origin_;
  int raster_width_ = 0;
  int raster_height_ = 0;
  std::vector<float> free_;
  bool any_free_ = false;
  std::vector<EvidenceArc> arcs_;
  std::vector<LikelihoodPoint> points_;
  std::vector<ReadingPoints> reading_points_;
};

}  // namespace nxtmap
