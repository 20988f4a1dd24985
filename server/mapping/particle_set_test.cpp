#include "server/mapping/particle_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/angle.h"
#include "server/mapping/testing/box_sweep.h"

namespace nxtmap {
namespace {

using test_data::BoxSweep;

GridGeometry Arena() { return GridGeometry::Centred({0.0, 0.0}, GridOptions{}); }

ParticleSetOptions SmallSet(int maps, int threads) {
  ParticleSetOptions o;
  o.map_count = maps;
  o.thread_count = threads;
  return o;
}

TEST(ParticleSetTest, StartsWithEqualMapsAtTheStartPose) {
  const ParticleSet set(Arena(), {0.1, 0.2, 0.3}, {0, 0, 0}, ParticleSetOptions{});
  ASSERT_EQ(set.size(), static_cast<std::size_t>(kDefaultMapCount));
  for (const Particle& p : set.particles()) {
    EXPECT_EQ(p.pose, (Pose2{0.1, 0.2, 0.3}));
    EXPECT_EQ(p.weight, 0.0);
    EXPECT_EQ(p.grid.TouchedTileCount(), 0u);
  }
  EXPECT_EQ(set.EffectiveSampleSize(), 100.0);
}

TEST(ParticleSetTest, MotionIsSampledPerMapAndMovesTheOdometryReference) {
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(50, 1));
  Rng rng(4);
  set.ApplyMotion({0, 0, 0}, {0.3, 0, 0}, rng);
  EXPECT_EQ(set.odom_reference(), (Pose2{0.3, 0, 0}));
  const Pose2 mean = set.WeightedMeanPose();
  EXPECT_NEAR(mean.x, 0.3, 0.003);
  EXPECT_NEAR(mean.y, 0.0, 0.001);
  EXPECT_NE(set[0].pose, set[1].pose);
  // The one-argument form moves on from the reference.
  set.ApplyMotion({0.6, 0, 0}, rng);
  EXPECT_NEAR(set.WeightedMeanPose().x, 0.6, 0.005);
}

TEST(ParticleSetTest, ReadingsArePlacedByTheOdometryChangeSinceTheMapPose) {
  ParticleSet set(Arena(), {1.0, 0.0, kPi / 2}, {0.5, 0.5, 0.0}, SmallSet(2, 1));
  SonarReading r;
  r.bearing_rad = 0.25;
  r.odom_pose = {0.5, 0.6, 0.5};  // 0.1 m ahead-left in odometry, turned by 0.5
  const Pose2 s = set.ReadingSensorPose(0, r);
  // In the map: the robot faces +y, so odometry's +y (its left) is the map's -x.
  EXPECT_NEAR(s.x, 0.9, 1e-12);
  EXPECT_NEAR(s.y, 0.0, 1e-12);
  EXPECT_NEAR(s.theta, kPi / 2 + 0.75, 1e-12);
}

TEST(ParticleSetTest, FirstSweepIsAppliedWithoutWeighting) {
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(5, 1));
  set.ApplyFirstSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  for (const Particle& p : set.particles()) {
    EXPECT_EQ(p.weight, 0.0);
    EXPECT_GT(p.grid.TouchedTileCount(), 0u);
  }
  // A wall cell ahead (x = 0.45) is occupied, the space before it free.
  const OccupancyGrid& g = set[0].grid;
  EXPECT_GT(g.Probability(g.geometry().WorldToCell({0.45, 0.01})), 0.5);
  EXPECT_LT(g.Probability(g.geometry().WorldToCell({0.2, 0.01})), 0.5);
}

TEST(ParticleSetTest, SweepIsWeightedAgainstTheGridBeforeIt) {
  // An unknown map (P = 0.5 everywhere) weighs every reading at most 0.5; had the sweep
  // been applied first, its own surface would match it.
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(3, 1));
  set.WeightSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  for (const Particle& p : set.particles()) {
    EXPECT_GT(p.weight, 0.3);
    EXPECT_LE(p.weight, 0.5);
  }
  // The same sweep weighed after being applied matches well.
  set.ApplySweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  set.WeightSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  EXPECT_GT(set[0].weight, 0.7);
}

TEST(ParticleSetTest, SweepWithNoEchoWeighsZeroAndResamplesNothing) {
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(4, 1));
  set.ApplyFirstSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  std::vector<SonarReading> silent = BoxSweep({0, 0, 0}, {0, 0, 0});
  for (SonarReading& r : silent) r.range_m.reset();
  Rng rng(1);
  const ResampleResult result = set.ProcessSweep(silent, rng);
  EXPECT_FALSE(result.resampled);
  for (const Particle& p : set.particles()) EXPECT_EQ(p.weight, 0.0);
}

TEST(ParticleSetTest, ResampledCopiesAreIndependentAfterAWrite) {
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(4, 1));
  const CellIndex cell{10, 10};
  set.mutable_particle(2).grid.SetLogOdds(cell, 3.0);
  set.mutable_particle(2).pose = {0.5, 0.0, 0.0};
  const double weights[] = {0.1, 0.2, 0.9, 0.3};
  for (std::size_t i = 0; i < 4; ++i) set.mutable_particle(i).weight = weights[i];
  Rng rng(1);
  const ResampleResult result = set.Resample(rng);
  ASSERT_TRUE(result.resampled);
  for (const Particle& p : set.particles()) {
    EXPECT_EQ(p.grid.LogOdds(cell), 3.0);
    EXPECT_EQ(p.pose, (Pose2{0.5, 0.0, 0.0}));
    EXPECT_EQ(p.weight, 0.9);
  }
  EXPECT_EQ(set[0].grid.SharedTileCount(), 1u);
  set.mutable_particle(1).grid.AddLogOdds(cell, -4.0);
  EXPECT_NEAR(set[1].grid.LogOdds(cell), -1.0, 1e-6);
  EXPECT_EQ(set[0].grid.LogOdds(cell), 3.0);
  EXPECT_EQ(set[2].grid.LogOdds(cell), 3.0);
  EXPECT_EQ(set[3].grid.LogOdds(cell), 3.0);
}

TEST(ParticleSetTest, BestIndexAndWeightedMeanPose) {
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(3, 1));
  set.mutable_particle(0).pose = {0.0, 0.0, kPi - 0.1};
  set.mutable_particle(1).pose = {1.0, 0.0, -kPi + 0.1};
  set.mutable_particle(2).pose = {5.0, 5.0, 0.0};
  set.mutable_particle(0).weight = 0.5;
  set.mutable_particle(1).weight = 0.5;
  set.mutable_particle(2).weight = 0.0;
  EXPECT_EQ(set.BestIndex(), 0u);  // the first of equals
  const Pose2 mean = set.WeightedMeanPose();
  EXPECT_NEAR(mean.x, 0.5, 1e-12);
  EXPECT_NEAR(mean.y, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(mean.theta), kPi, 1e-12);  // wraps, not 0
  EXPECT_NEAR(set.EffectiveSampleSize(), 2.0, 1e-12);
  set.SetAllPoses({1, 2, 3});
  EXPECT_EQ(set[2].pose, (Pose2{1, 2, 3}));
}

TEST(ParticleSetTest, SynchronisingResetsTheOdometryReference) {
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, SmallSet(3, 1));
  set.ResetOdometryReference({0.2, 0.1, 0.3});
  EXPECT_EQ(set.odom_reference(), (Pose2{0.2, 0.1, 0.3}));
  SonarReading r;
  r.odom_pose = {0.2, 0.1, 0.3};
  const Pose2 s = set.ReadingSensorPose(0, r);
  EXPECT_NEAR(s.x, set[0].pose.x, 1e-12);
  EXPECT_NEAR(s.y, set[0].pose.y, 1e-12);
  EXPECT_NEAR(s.theta, set[0].pose.theta, 1e-12);
}

// Runs a short session (first sweep, two moves with sweeps and resampling) and returns it.
ParticleSet RunSession(int threads) {
  ParticleSetOptions options = SmallSet(24, threads);
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, options);
  Rng rng(77);
  set.ApplyFirstSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  set.ApplyMotion({0.1, 0.0, 0.0}, rng);
  set.ProcessSweep(BoxSweep({0.1, 0.01, 0.02}, {0.1, 0, 0}), rng);
  set.ApplyMotion({0.1, 0.1, kPi / 2}, rng);
  set.ProcessSweep(BoxSweep({0.11, 0.1, kPi / 2 + 0.03}, {0.1, 0.1, kPi / 2}), rng);
  return set;
}

TEST(ParticleSetTest, SameSeedSameMapsWithOneThreadOrTwo) {
  const ParticleSet one = RunSession(1);
  const ParticleSet two = RunSession(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].pose, two[i].pose) << i;
    ASSERT_EQ(one[i].weight, two[i].weight) << i;
    const OccupancyGrid& a = one[i].grid;
    const OccupancyGrid& b = two[i].grid;
    ASSERT_EQ(a.TouchedTileCount(), b.TouchedTileCount());
    int cells = 0;
    a.ForEachTouchedCell([&](CellIndex c, double log_odds) {
      ++cells;
      ASSERT_EQ(log_odds, b.LogOdds(c));  // bit-identical
    });
    EXPECT_GT(cells, 0);
  }
  EXPECT_NE(one[0].pose, one[5].pose);
}

TEST(ParticleSetTest, BetterPosesWeighMore) {
  // The odometry reports 0.1 m; the robot really drove 0.13 m. After the move, maps whose
  // pose is nearer the truth should match the new sweep better.
  ParticleSetOptions options = SmallSet(100, 1);
  options.motion.c = 0.3;  // wide enough that some maps land near the truth
  ParticleSet set(Arena(), {0, 0, 0}, {0, 0, 0}, options);
  Rng rng(8);
  set.ApplyFirstSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  set.ApplyMotion({0.1, 0.0, 0.0}, rng);
  const Pose2 truth{0.13, 0.0, 0.0};
  set.WeightSweep(BoxSweep(truth, {0.1, 0, 0}));
  const Particle& best = set.Best();
  std::vector<double> errors;
  for (const Particle& p : set.particles()) errors.push_back(Distance(p.pose.Position(), truth.Position()));
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(Distance(best.pose.Position(), truth.Position()), errors[errors.size() / 4]);
  EXPECT_GT(best.weight, 0.5);
}

}  // namespace
}  // namespace nxtmap
