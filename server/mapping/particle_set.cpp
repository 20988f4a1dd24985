#include "server/mapping/particle_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "common/check.h"
#include "server/mapping/evidence_inserter.h"
#include "server/mapping/parallel_for.h"
#include "server/mapping/sonar_inserter.h"

namespace nxtmap {

ParticleSet::ParticleSet(const GridGeometry& geometry, const Pose2& start_pose,
                         const Pose2& start_odom, const ParticleSetOptions& options)
    : geometry_(geometry), options_(options), odom_reference_(start_odom) {
  NXTMAP_CHECK(options.map_count > 0, "a particle set needs at least one map");
  particles_.assign(static_cast<std::size_t>(options.map_count),
                    Particle{OccupancyGrid(geometry, std::make_shared<TilePool>()), start_pose, 0.0});
}

// Seed Algorithm 1, motion step. The per-map seeds come from `rng` in map order, so map i
// gets the same noise whichever thread runs it.
void ParticleSet::ApplyMotion(const Pose2& odom_last, const Pose2& odom_current, Rng& rng) {
  std::vector<std::uint64_t> seeds(particles_.size());
  for (auto& seed : seeds) seed = rng();
  const double turn_sigma = std::sqrt(pending_turn_variance_);
  ParallelFor(particles_.size(), options_.thread_count, [&](std::size_t i) {
    Rng map_rng(seeds[i]);
    Pose2 pose = particles_[i].pose;
    // The sweep's turning happened before this motion, at the sweep's position.
    if (turn_sigma > 0.0) pose = MakePose(pose.x, pose.y, pose.theta + turn_sigma * map_rng.Gaussian());
    particles_[i].pose = SampleMotion(pose, odom_last, odom_current, options_.motion, map_rng);
  });
  pending_turn_variance_ = 0.0;
  odom_reference_ = odom_current;
}

void ParticleSet::ApplyMotion(const Pose2& odom_current, Rng& rng) {
  const Pose2 odom_last = odom_reference_;
  ApplyMotion(odom_last, odom_current, rng);
}

Pose2 ParticleSet::ReadingSensorPose(std::size_t index, const SonarReading& reading) const {
  const Pose2 robot = Compose(particles_[index].pose, Between(odom_reference_, reading.odom_pose));
  return SensorPose(robot, reading.bearing_rad);
}

// docs/algorithms.md "Mapping loop": the sweep weight is the mean of the reading weights, each
// against the grid before the sweep (this runs before ApplySweep).
void ParticleSet::WeightSweep(std::span<const SonarReading> readings) {
  if (options_.sonar_model == SonarModelKind::kBeam) return WeightSweepBeam(readings);
  WeightSweepSeed(readings);
}

// docs/sensor_model.md "The sweep's likelihood": w_i <- w_i * exp(temper * log L_i), in log
// space relative to the largest, so that no weight underflows to 0 for all maps.
void ParticleSet::WeightSweepBeam(std::span<const SonarReading> readings) {
  const SweepEvidence evidence(readings, odom_reference_, geometry_.resolution_m(), options_.beam);
  const SweepScorer scorer(evidence, options_.likelihood);
  std::vector<double> log_likelihood(particles_.size(), 0.0);
  std::vector<int> evaluations(particles_.size(), 0);
  ParallelFor(particles_.size(), options_.thread_count, [&](std::size_t i) {
    const MatchResult m = MatchSweep(scorer, particles_[i].grid, particles_[i].pose, options_.scan_match);
    particles_[i].pose = m.pose;
    log_likelihood[i] = m.log_likelihood;
    evaluations[i] = m.evaluations;
  });
  last_match_evaluations_ = 0;
  for (const int e : evaluations) last_match_evaluations_ += e;
  double total = 0.0;
  for (const Particle& p : particles_) total += p.weight;
  const bool uniform = !(total > 0.0);
  std::vector<double> log_w(particles_.size());
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double prior = uniform ? 1.0 : particles_[i].weight;
    log_w[i] = prior > 0.0 ? std::log(prior) + options_.likelihood.temper * log_likelihood[i]
                           : -std::numeric_limits<double>::infinity();
    top = std::max(top, log_w[i]);
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].weight = std::exp(log_w[i] - top);
    sum += particles_[i].weight;
  }
  for (Particle& p : particles_) p.weight /= sum;
}

void ParticleSet::WeightSweepSeed(std::span<const SonarReading> readings) {
  ParallelFor(particles_.size(), options_.thread_count, [&](std::size_t i) {
    double sum = 0.0;
    int weighted = 0;
    for (const SonarReading& reading : readings) {
      if (IsNoEcho(reading.range_m, options_.sonar)) continue;  // no endpoint, no evidence
      sum += WeightReading(particles_[i].grid, ReadingSensorPose(i, reading), *reading.range_m,
                           options_.weighting);
      ++weighted;
    }
    particles_[i].weight = weighted > 0 ? sum / weighted : 0.0;
  });
}

void ParticleSet::ApplySweep(std::span<const SonarReading> readings) {
  // The sweep's turning (readings in order; the turn before the first was a motion's).
  if (options_.sweep_turn_noise > 0.0) {
    double turns_squared = 0.0;
    for (std::size_t k = 1; k < readings.size(); ++k) {
      const double turn = AngleDiff(readings[k].odom_pose.theta, readings[k - 1].odom_pose.theta);
      turns_squared += turn * turn;
    }
    const double sigma_per_rad = options_.sweep_turn_noise * options_.motion.a;
    pending_turn_variance_ += sigma_per_rad * sigma_per_rad * turns_squared;
  }
  if (options_.sonar_model == SonarModelKind::kBeam) {
    const SweepEvidence evidence(readings, odom_reference_, geometry_.resolution_m(), options_.beam);
    if (evidence.empty()) return;
    ParallelFor(particles_.size(), options_.thread_count, [&](std::size_t i) {
      InsertSweepEvidence(particles_[i].grid, particles_[i].pose, evidence);
    });
    return;
  }
  ParallelFor(particles_.size(), options_.thread_count, [&](std::size_t i) {
    // All readings at once, so that a sweep turning in place shares each cell's distance
    // and bearing (InsertReadings).
    std::vector<ConeReading> cones;
    cones.reserve(readings.size());
    for (const SonarReading& reading : readings) {
      cones.push_back({ReadingSensorPose(i, reading), reading.range_m});
    }
    InsertReadings(particles_[i].grid, cones, options_.sonar, options_.simd_level);
  });
}

ResampleResult ParticleSet::Resample(Rng& rng) {
  std::vector<double> weights(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) weights[i] = particles_[i].weight;
  ResampleResult result = nxtmap::Resample(weights, options_.resampling, rng);
  // Copies share tiles (copy-on-write); a map's last use is moved rather than copied.
  std::vector<std::size_t> uses_left(particles_.size(), 0);
  for (std::size_t s : result.source) ++uses_left[s];
  std::vector<Particle> next;
  next.reserve(particles_.size());
  for (std::size_t s : result.source) {
    if (--uses_left[s] == 0) {
      next.push_back(std::move(particles_[s]));
    } else {
      next.push_back(particles_[s]);
    }
  }
  particles_ = std::move(next);
  if (options_.sonar_model == SonarModelKind::kBeam && result.resampled) {
    for (Particle& p : particles_) p.weight = 1.0 / static_cast<double>(particles_.size());
  }
  return result;
}

ResampleResult ParticleSet::ProcessSweep(std::span<const SonarReading> readings, Rng& rng) {
  WeightSweep(readings);
  ApplySweep(readings);
  return Resample(rng);
}

std::size_t ParticleSet::BestIndex() const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < particles_.size(); ++i) {
    if (particles_[i].weight > particles_[best].weight) best = i;
  }
  return best;
}

Pose2 ParticleSet::WeightedMeanPose() const {
  double total = 0.0;
  for (const Particle& p : particles_) total += p.weight;
  const bool uniform = !(total > 0.0);
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0, sum = 0.0;
  for (const Particle& p : particles_) {
    const double w = uniform ? 1.0 : p.weight;
    x += w * p.pose.x;
    y += w * p.pose.y;
    c += w * std::cos(p.pose.theta);
    s += w * std::sin(p.pose.theta);
    sum += w;
  }
  return MakePose(x / sum, y / sum, std::atan2(s, c));
}

double ParticleSet::EffectiveSampleSize() const {
  std::vector<double> weights(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) weights[i] = particles_[i].weight;
  return nxtmap::EffectiveSampleSize(weights);
}

void ParticleSet::SetAllPoses(const Pose2& pose) {
  for (Particle& p : particles_) p.pose = pose;
}

}  // namespace nxtmap
