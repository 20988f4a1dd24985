// The particle set on the beam model (docs/sensor_model.md): weights that discriminate,
// scan-matched poses, weights carried until resampling, the sweep's turning as noise.
#include "server/mapping/particle_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "server/mapping/testing/room_sweep.h"

namespace nxtmap {
namespace {

using test_data::RoomSweep;

constexpr double kHalfSide = 0.6;

ParticleSetOptions BeamSet(int maps) {
  ParticleSetOptions o;
  o.map_count = maps;
  o.sonar_model = SonarModelKind::kBeam;
  o.resampling.method = ResamplingMethod::kSystematic;
  o.sweep_turn_noise = 1.0;
  return o;
}

GridGeometry Room() { return GridGeometry::Centred({0, 0}, GridOptions{0.02, 1.6, 1.6}); }

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Every map shares the first sweep's map here, so the scan matcher brings each map's pose
// to nearly the same place and their weights stay close: the estimate must beat odometry.
TEST(ParticleSetBeamTest, TheMatchedPosesBeatOdometry) {
  const Pose2 start{0, 0, 0};
  ParticleSet set(Room(), start, start, BeamSet(100));
  Rng rng(7);
  set.ApplyFirstSweep(RoomSweep(start, start, kHalfSide));
  // The robot drove 0.25 m but its odometry says 0.22 m and a 3 degree turn it never made.
  const Pose2 truth{0.25, 0.0, 0.0};
  const Pose2 odom{0.22, 0.0, DegToRad(3.0)};
  set.ApplyMotion(odom, rng);
  const auto readings = RoomSweep(truth, odom, kHalfSide);
  set.WeightSweep(readings);
  double sum = 0.0;
  for (const Particle& p : set.particles()) sum += p.weight;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_GT(set.last_match_evaluations(), 100);
  const Pose2 estimate = set.WeightedMeanPose();
  EXPECT_LT(Distance(estimate, truth), 0.5 * Distance(odom, truth));
  EXPECT_LT(std::abs(AngleDiff(estimate.theta, truth.theta)), DegToRad(3.0));
}

// Without the scan matcher the weights alone must find the maps near the truth.
TEST(ParticleSetBeamTest, WeightsDiscriminateBetweenPoses) {
  const Pose2 start{0, 0, 0};
  ParticleSetOptions o = BeamSet(200);
  o.scan_match.enabled = false;
  o.motion.c = 0.2;  // a wide cloud, so that some maps are far off
  ParticleSet set(Room(), start, start, o);
  Rng rng(5);
  set.ApplyFirstSweep(RoomSweep(start, start, kHalfSide));
  const Pose2 truth{0.25, 0.0, 0.0};
  set.ApplyMotion(truth, rng);
  set.WeightSweep(RoomSweep(truth, truth, kHalfSide));
  EXPECT_LT(set.EffectiveSampleSize(), 0.9 * 200);
  EXPECT_GT(set.EffectiveSampleSize(), 0.05 * 200);
  // The heaviest maps are the nearest: the weighted mean beats the plain mean.
  double plain = 0.0;
  for (const Particle& p : set.particles()) plain += std::abs(p.pose.x - truth.x);
  plain /= 200;
  double weighted = 0.0;
  for (const Particle& p : set.particles()) weighted += p.weight * std::abs(p.pose.x - truth.x);
  EXPECT_LT(weighted, 0.8 * plain);
}

// Below the N_eff threshold (fraction 1: any spread at all) the maps are resampled and start
// again with equal weights; above it (fraction near 0) each keeps its weight for the next sweep.
TEST(ParticleSetBeamTest, WeightsAreCarriedUntilResampledThenEqual) {
  const Pose2 start{0, 0, 0};
  for (const bool resample : {true, false}) {
    ParticleSetOptions o = BeamSet(50);
    o.resampling.min_effective_fraction = resample ? 1.0 : 1e-9;
    ParticleSet set(Room(), start, start, o);
    Rng rng(3);
    set.ApplyFirstSweep(RoomSweep(start, start, kHalfSide));
    set.ApplyMotion({0.1, 0.0, 0.0}, rng);
    const auto readings = RoomSweep({0.1, 0, 0}, {0.1, 0, 0}, kHalfSide);
    set.WeightSweep(readings);
    std::vector<double> weighed;
    for (const Particle& p : set.particles()) weighed.push_back(p.weight);
    ASSERT_LT(set.EffectiveSampleSize(), 50.0);  // the weights differ
    set.ApplySweep(readings);
    const ResampleResult r = set.Resample(rng);
    EXPECT_EQ(r.resampled, resample);
    for (std::size_t i = 0; i < weighed.size(); ++i) {
      EXPECT_DOUBLE_EQ(set[i].weight, resample ? 1.0 / 50 : weighed[i]) << i;
    }
  }
}

TEST(ParticleSetBeamTest, TheSweepsTurningSpreadsTheHeadingsBeforeTheNextMotion) {
  const Pose2 start{0, 0, 0};
  for (const double factor : {0.0, 1.0}) {
    ParticleSetOptions o = BeamSet(400);
    o.sweep_turn_noise = factor;
    ParticleSet set(Room(), start, start, o);
    Rng rng(11);
    set.ApplySweep(RoomSweep(start, start, kHalfSide));
    set.ApplyMotion(start, rng);  // no motion: only the sweep's turning
    double sq = 0.0;
    for (const Particle& p : set.particles()) sq += p.pose.theta * p.pose.theta;
    const double spread = std::sqrt(sq / 400);
    // 22 turns of 15 degrees, each erring by A per radian.
    const double expected = factor * o.motion.a * kSweepStepRad * std::sqrt(22.0);
    EXPECT_NEAR(spread, expected, 0.1 * expected + 1e-12) << factor;
  }
}

}  // namespace
}  // namespace nxtmap
