#pragma once
// The set of maps (docs/algorithms.md "Mapping loop" and "Session flow"; seed Algorithm 1 and
// 4.3): N occupancy grids, each with its own robot pose and weight. Each step is applied to
// every map: motion (seed Algorithm 2), sweep weighting (Algorithm 3), sweep insertion
// (Algorithm 4), resampling (Algorithm 5).
//
// Frames. Every map pose is the robot pose in that map's frame at the odometry pose
// odom_reference() (the odometry at the last ApplyMotion, or at construction / the last
// ResetOdometryReference). A reading taken at odometry pose q from bearing b is placed in
// map m at  m.pose (+) Between(odom_reference(), q) (+) (0, 0, b): the odometry change
// since the maps were last moved (the turning within a sweep) is taken as exact; the next
// ApplyMotion from odom_reference() samples noise for all of it.

#include <cstddef>
#include <span>
#include <vector>

#include "common/pose2.h"
#include "common/rng.h"
#include "common/sonar_reading.h"
#include "common/sweep_spec.h"
#include "server/mapping/grid_geometry.h"
#include "server/mapping/map_weighting.h"
#include "server/mapping/motion_model.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"
#include "server/mapping/resampling.h"
#include "server/mapping/scan_matcher.h"
#include "server/mapping/sonar_inserter.h"
#include "server/mapping/sweep_evidence.h"
#include "server/mapping/sweep_likelihood.h"

namespace nxtmap {

// Seed 3.1: a set of 50 to 100 maps.
inline constexpr int kDefaultMapCount = 100;

struct Particle {
  OccupancyGrid grid;
  Pose2 pose;
  double weight = 0.0;
};

// What a sweep does to the maps. kSeedCone: the seed's cone model (perception_model.h),
// weights by map weighting (map_weighting.h), set afresh each sweep. kBeam: the long-range
// beam and arc model (beam_model.h, evidence_inserter.h), each map's pose scan-matched
// (scan_matcher.h) and its weight multiplied by the tempered sweep likelihood
// (sweep_likelihood.h), carried over sweeps until the maps are resampled.
enum class SonarModelKind { kSeedCone, kBeam };

// The value-initialised options are the seed's algorithms (the `seed` preset's mapping); the
// config's default preset (server/session/presets.h) is the beam model.
struct ParticleSetOptions {
  int map_count = kDefaultMapCount;
  GridOptions grid;
  MotionNoise motion;
  SonarModelKind sonar_model = SonarModelKind::kSeedCone;
  SonarOptions sonar;                // kSeedCone
  WeightingOptions weighting;        // kSeedCone
  BeamModelOptions beam;             // kBeam
  LikelihoodOptions likelihood;      // kBeam
  ScanMatchOptions scan_match;       // kBeam
  // The sweep turns the robot in place by its step between readings, and the heading errs
  // there as in any turn: before the next motion every map's heading is perturbed by
  // N(0, sweep_turn_noise * A * sqrt(sum of the sweep's turns squared)). 0 (the seed's): the
  // sweep's turning is taken as exact.
  double sweep_turn_noise = 0.0;
  ResamplingOptions resampling;
  // Threads of the parallel loop over maps (1 = the caller's thread only). The result is
  // bit-identical for any value.
  int thread_count = 1;
  // The inserter's inner loops (sonar_inserter.h): the same maps, bit for bit, for any
  // level the CPU runs; kBest is the fastest.
  SimdLevel simd_level = SimdLevel::kBest;
};

class ParticleSet {
 public:
  // options.map_count maps over `geometry`, all at `start_pose` with weight 0 and unknown
  // grids; the robot's odometry reads `start_odom` there.
  ParticleSet(const GridGeometry& geometry, const Pose2& start_pose, const Pose2& start_odom,
              const ParticleSetOptions& options);

  // Seed Algorithm 2 on every map for the odometry change odom_last -> odom_current, then
  // odom_reference() = odom_current. One 64-bit seed per map is drawn from `rng` in map
  // order before the (maybe parallel) loop, so results do not depend on thread_count.
  // odom_last should be odom_reference() (see the frame note above).
  void ApplyMotion(const Pose2& odom_last, const Pose2& odom_current, Rng& rng);
  // ApplyMotion(odom_reference(), odom_current, rng).
  void ApplyMotion(const Pose2& odom_current, Rng& rng);

  // kSeedCone: sets every map's weight to the mean of WeightReading over the readings that
  // have an echo (docs/algorithms.md "Mapping loop"), each against the grid as it is now,
  // i.e. before the sweep is applied. No-echo readings are not weighted; a sweep with no
  // echo at all gives every map weight 0 (no evidence: nothing passes the seed threshold, so
  // nothing is resampled, as in a newly seen area).
  // kBeam: moves each map's pose to its scan match (when enabled) and multiplies its weight
  // by exp(temper * log-likelihood), normalised so the weights sum to 1.
  void WeightSweep(std::span<const SonarReading> readings);
  // Inserts every reading into every map's grid (seed Algorithm 4, in order; or the beam
  // model's evidence), and notes the sweep's turning for the next motion.
  void ApplySweep(std::span<const SonarReading> readings);
  // Resamples by options.resampling (seed Algorithm 5 by default); reorders and copies maps.
  // kBeam: resampled maps start again with equal weights.
  ResampleResult Resample(Rng& rng);

  // The first sweep at the start node: applied to every map, no weighting, no resampling
  // (docs/algorithms.md "Session flow").
  void ApplyFirstSweep(std::span<const SonarReading> readings) { ApplySweep(readings); }
  // A sweep at a later node: WeightSweep, ApplySweep, Resample.
  ResampleResult ProcessSweep(std::span<const SonarReading> readings, Rng& rng);

  // The map with the highest weight (the first of equals).
  std::size_t BestIndex() const;
  const Particle& Best() const { return particles_[BestIndex()]; }
  // Weighted mean of the map poses (heading by the weighted mean of unit vectors);
  // weights all 0 count as equal.
  Pose2 WeightedMeanPose() const;
  double EffectiveSampleSize() const;
  // Scan-match evaluations of the last WeightSweep, summed over the maps (kBeam).
  long long last_match_evaluations() const { return last_match_evaluations_; }

  // Every map's pose becomes `pose` (weights and grids are kept).
  void SetAllPoses(const Pose2& pose);
  // The robot's odometry now reads `odom_pose` at the maps' current poses, e.g. after the
  // session synchronised the robot to Best().pose (seed 4.3) with SetPose(Best().pose):
  // then ResetOdometryReference(Best().pose). Map poses are unchanged.
  void ResetOdometryReference(const Pose2& odom_pose) { odom_reference_ = odom_pose; }
  const Pose2& odom_reference() const { return odom_reference_; }

  // The pose of a reading's sensor in map `index` (the frame note above).
  Pose2 ReadingSensorPose(std::size_t index, const SonarReading& reading) const;

  std::size_t size() const { return particles_.size(); }
  const Particle& operator[](std::size_t i) const { return particles_[i]; }
  // Direct access to one map (tests, restoring a saved set); keep the grid's geometry.
  Particle& mutable_particle(std::size_t i) { return particles_[i]; }
  const std::vector<Particle>& particles() const { return particles_; }
  const GridGeometry& geometry() const { return geometry_; }
  const ParticleSetOptions& options() const { return options_; }

 private:
  GridGeometry geometry_;
  ParticleSetOptions options_;
  void WeightSweepSeed(std::span<const SonarReading> readings);
  void WeightSweepBeam(std::span<const SonarReading> readings);

  std::vector<Particle> particles_;
  Pose2 odom_reference_;
  // Variance (rad^2) of the heading error of the sweep turning since the last motion.
  double pending_turn_variance_ = 0.0;
  long long last_match_evaluations_ = 0;
};

}  // namespace nxtmap
