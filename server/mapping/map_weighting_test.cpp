#include "server/mapping/map_weighting.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"
#include "server/mapping/sonar_inserter.h"
#include "server/mapping/testing/reference_models.h"

namespace nxtmap {
namespace {

const WeightingOptions kWeighting;  // sigma = 0.05 m

GridGeometry Arena() { return GridGeometry::Centred({0.0, 0.0}, GridOptions{}); }

TEST(MapWeightingTest, DistanceLikelihoodIsAnUnnormalisedGaussian) {
  EXPECT_EQ(DistanceLikelihood(0.0, kWeighting), 1.0);
  EXPECT_NEAR(DistanceLikelihood(0.05, kWeighting), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(DistanceLikelihood(0.1, kWeighting), std::exp(-2.0), 1e-15);
}

TEST(MapWeightingTest, PerfectlyMatchingReadingWeighsOne) {
  OccupancyGrid grid(Arena());
  const CellIndex wall = grid.geometry().WorldToCell({0.31, 0.01});
  grid.SetLogOdds(wall, kLogOddsBound);
  // The endpoint is the wall cell's centre, the cell certain (P = 1 - 2e-9).
  EXPECT_NEAR(WeightReading(grid, {0.01, 0.01, 0.0}, 0.3, kWeighting), 1.0, 1e-8);
}

TEST(MapWeightingTest, NearerAndMoreCertainObstaclesWeighMore) {
  OccupancyGrid grid(Arena());
  grid.SetLogOdds(grid.geometry().WorldToCell({0.31, 0.01}), 3.0);
  const double on = WeightReading(grid, {0.01, 0.01, 0.0}, 0.3, kWeighting);
  const double off = WeightReading(grid, {0.01, 0.01, 0.0}, 0.26, kWeighting);
  EXPECT_GT(on, off);
  EXPECT_NEAR(on, LogOddsToProbability(3.0), 1e-9);
  // An unknown map: P = 0.5 everywhere, so the nearest cell centre wins.
  const OccupancyGrid unknown(Arena());
  EXPECT_NEAR(WeightReading(unknown, {0.01, 0.01, 0.0}, 0.3, kWeighting), 0.5, 1e-12);
}

TEST(MapWeightingTest, OnlyGridCellsTakePart) {
  // As in the seed's loop over the grid: an endpoint off the grid is weighed against the
  // grid's cells only, however far.
  OccupancyGrid grid(GridGeometry(Vec2{0.0, 0.0}, 0.02, 10, 10));
  grid.SetLogOdds({9, 9}, kLogOddsBound);
  const double w = WeightReading(grid, {0.19 + 0.03, 0.19, kPi}, 0.0, kWeighting);
  EXPECT_NEAR(w, DistanceLikelihood(0.03, kWeighting) * LogOddsToProbability(kLogOddsBound), 1e-12);
  EXPECT_NEAR(WeightReading(grid, {5.0, 5.0, 0.0}, 0.3, kWeighting),
              reference::WeightReading(grid, {5.0, 5.0, 0.0}, 0.3, kWeighting.sigma_m), 1e-12);
}

// Property test: the ring search gives the seed's whole-grid maximum
// (reference::WeightReading) on random maps, poses and readings.
TEST(MapWeightingTest, MatchesTheLiteralSeedLoop) {
  Rng rng(99);
  const GridGeometry geometry(Vec2{-0.6, -0.5}, 0.02, 60, 50);
  const SonarOptions sonar;
  int checked = 0;
  for (int trial = 0; trial < 8; ++trial) {
    OccupancyGrid grid(geometry);
    // A map built from readings (realistic blobs of surface and free space) plus noise.
    for (int r = 0; r < 30; ++r) {
      InsertReading(grid, MakePose(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.4, 0.4), rng.Uniform(-kPi, kPi)),
                    rng.Uniform(0.05, 0.5), sonar);
    }
    for (int i = 0; i < 100; ++i) {
      const CellIndex c{static_cast<int>(rng.UniformIndex(60)), static_cast<int>(rng.UniformIndex(50))};
      grid.SetLogOdds(c, rng.Uniform(-kLogOddsBound, kLogOddsBound));
    }
    if (trial == 0) grid = OccupancyGrid(geometry);  // also an unknown map
    for (int r = 0; r < 40; ++r) {
      const Pose2 sensor = MakePose(rng.Uniform(-0.9, 0.9), rng.Uniform(-0.8, 0.8), rng.Uniform(-kPi, kPi));
      const double range = rng.Uniform(0.0, 0.6);
      const WeightingOptions options{rng.Bernoulli(0.5) ? 0.05 : rng.Uniform(0.01, 0.2)};
      ASSERT_NEAR(WeightReading(grid, sensor, range, options),
                  reference::WeightReading(grid, sensor, range, options.sigma_m), 1e-9);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 320);
}

}  // namespace
}  // namespace nxtmap
