#include "server/mapping/sonar_inserter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/rng.h"
#include "server/mapping/testing/reference_models.h"

namespace nxtmap {
namespace {

const SonarOptions kSonar;

GridGeometry Arena() { return GridGeometry::Centred({0.0, 0.0}, GridOptions{}); }

// The sensor sits at the centre of cell (40, 40) of the seed arena, facing +x.
struct Fixture {
  OccupancyGrid grid{Arena()};
  Pose2 sensor{0.01, 0.01, 0.0};
  double P(double forward_m, double left_m) const {
    return grid.Probability(grid.geometry().WorldToCell({sensor.x + forward_m, sensor.y + left_m}));
  }
};

TEST(SonarInserterTest, SurfaceOccupiedFreeSpaceFree) {
  Fixture f;
  InsertReading(f.grid, f.sensor, 0.3, kSonar);
  EXPECT_GT(f.P(0.30, 0.0), 0.5);   // surface, on axis
  EXPECT_GT(f.P(0.32, 0.04), 0.5);  // surface, off axis
  EXPECT_LT(f.P(0.10, 0.0), 0.5);   // free space
  EXPECT_LT(f.P(0.20, -0.04), 0.5);
  EXPECT_EQ(f.P(0.38, 0.0), 0.5);   // beyond v + e: untouched
}

TEST(SonarInserterTest, MoreCertainNearerTheSensorAndTheAxis) {
  Fixture f;
  InsertReading(f.grid, f.sensor, 0.4, kSonar);
  // Free space: nearer and more central cells are more surely free.
  EXPECT_LT(f.P(0.06, 0.0), f.P(0.20, 0.0));
  EXPECT_LT(f.P(0.20, 0.0), f.P(0.20, 0.06));
  // Surface: more central cells are more surely occupied.
  EXPECT_GT(f.P(0.40, 0.0), f.P(0.40, 0.10));
  // Surface nearer the sensor is more certain (two readings, two grids).
  Fixture near, far;
  InsertReading(near.grid, near.sensor, 0.2, kSonar);
  InsertReading(far.grid, far.sensor, 0.4, kSonar);
  EXPECT_GT(near.P(0.2, 0.0), far.P(0.4, 0.0));
}

TEST(SonarInserterTest, CellsOutsideTheConeAreUntouched) {
  Fixture f;
  const Pose2 sensor{0.013, -0.021, 2.5};
  InsertReading(f.grid, sensor, 0.35, kSonar);
  int inside = 0;
  const GridGeometry& g = f.grid.geometry();
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const ConePoint p = ToConePoint(sensor, g.CellCentre({x, y}));
      if (ClassifyConePoint(p.distance_m, p.angle_off_axis_rad, 0.35, kSonar) ==
          ConeRegion::kOutside) {
        ASSERT_EQ(f.grid.LogOdds({x, y}), 0.0) << x << "," << y;
      } else {
        ++inside;
      }
    }
  }
  EXPECT_GT(inside, 50);
}

TEST(SonarInserterTest, NoEchoClearsTheConeToTheReliableRange) {
  Fixture f;
  InsertReading(f.grid, f.sensor, std::nullopt, kSonar);
  int free = 0;
  f.grid.ForEachTouchedCell([&](CellIndex, double log_odds) {
    EXPECT_LE(log_odds, 0.0);  // no surface anywhere
    free += log_odds < 0.0;
  });
  EXPECT_GT(free, 100);
  EXPECT_LT(f.P(0.48, 0.0), 0.5);
  EXPECT_EQ(f.P(0.52, 0.0), 0.5);
  // A reading at or beyond R is a no-echo reading too.
  Fixture g;
  InsertReading(g.grid, g.sensor, 0.6, kSonar);
  g.grid.ForEachTouchedCell([&](CellIndex c, double log_odds) {
    EXPECT_EQ(log_odds, f.grid.LogOdds(c));
  });
}

TEST(SonarInserterTest, WritesOnlyTilesTheConeReaches) {
  OccupancyGrid grid(GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 10.0, 10.0}));
  InsertReading(grid, {0.3, 0.3, 0.7}, 0.4, kSonar);
  EXPECT_GE(grid.TouchedTileCount(), 1u);
  EXPECT_LE(grid.TouchedTileCount(), 4u);
}

TEST(SonarInserterTest, ReadingsOffTheGridAreClipped) {
  OccupancyGrid grid(Arena());
  InsertReading(grid, {0.7, 0.0, 0.0}, 0.3, kSonar);    // cone mostly beyond the right edge
  InsertReading(grid, {5.0, 5.0, 0.0}, 0.3, kSonar);    // entirely outside
  EXPECT_LT(grid.Probability(grid.geometry().WorldToCell({0.79, 0.0})), 0.5);
  EXPECT_EQ(grid.TouchedTileCount(), 1u);
}

// Property test: the bounding-box inserter gives the same cells as the seed's whole-grid
// loop (reference::ApplyReading) over random poses, ranges and prior maps.
TEST(SonarInserterTest, MatchesTheLiteralSeedLoop) {
  Rng rng(2024);
  const GridGeometry geometry(Vec2{-0.5, -0.4}, 0.02, 50, 45);
  // The seed's sonar, a wider cone and a very wide one, with other ranges and clamps.
  SonarOptions wider;
  wider.half_angle_rad = DegToRad(35.0);
  wider.range_m = 0.6;
  SonarOptions widest;
  widest.half_angle_rad = DegToRad(85.0);
  widest.p_max = 0.9;
  const SonarOptions sonars[] = {kSonar, kSonar, kSonar, kSonar, wider, widest};
  for (int trial = 0; trial < 6; ++trial) {
    const SonarOptions& sonar = sonars[trial];
    OccupancyGrid fast(geometry);
    for (int i = 0; i < 300; ++i) {
      fast.SetLogOdds({static_cast<int>(rng.UniformIndex(50)), static_cast<int>(rng.UniformIndex(45))},
                      rng.Uniform(-5.0, 5.0));
    }
    OccupancyGrid slow = fast;
    for (int r = 0; r < 40; ++r) {
      const Pose2 sensor = MakePose(rng.Uniform(-0.8, 0.8), rng.Uniform(-0.7, 0.7),
                                    rng.Uniform(-kPi, kPi));
      std::optional<double> range;
      const double u = rng.Uniform();
      if (u < 0.2) {
        range = std::nullopt;
      } else if (u < 0.3) {
        range = rng.Uniform(0.0, 0.06);  // shorter than the error margin
      } else if (u < 0.4) {
        range = rng.Uniform(0.5, 1.0);   // beyond R
      } else {
        range = rng.Uniform(0.06, 0.5);
      }
      InsertReading(fast, sensor, range, sonar);
      reference::ApplyReading(slow, sensor, range, sonar);
    }
    for (int y = 0; y < geometry.height(); ++y) {
      for (int x = 0; x < geometry.width(); ++x) {
        ASSERT_NEAR(fast.LogOdds({x, y}), slow.LogOdds({x, y}), 1e-9) << x << "," << y;
      }
    }
  }
}

// A sweep turning in place (InsertReadings shares distances and bearings across readings
// of one position): the same cells, bit for bit, as InsertReading one reading after the
// other, and the seed's whole-grid loop to 1e-9; positions change mid-way and back.
TEST(SonarInserterTest, SweepInPlaceMatchesReadingByReadingAndTheSeedLoop) {
  Rng rng(77);
  const GridGeometry geometry(Vec2{-0.6, -0.55}, 0.02, 60, 55);
  SonarOptions wide;
  wide.half_angle_rad = DegToRad(100.0);
  for (const SonarOptions& sonar : {kSonar, wide}) {
    for (int trial = 0; trial < 4; ++trial) {
      OccupancyGrid batch(geometry);
      for (int i = 0; i < 300; ++i) {
        batch.SetLogOdds({static_cast<int>(rng.UniformIndex(60)), static_cast<int>(rng.UniformIndex(55))},
                         rng.Uniform(-5.0, 5.0));
      }
      OccupancyGrid single = batch, slow = batch;
      std::vector<ConeReading> sweep;
      const Vec2 a{rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3)};
      const Vec2 b{a.x + 0.013, a.y - 0.007};
      const double start = rng.Uniform(-kPi, kPi);
      for (int k = 0; k < 40; ++k) {  // more than one group of 32
        const Vec2 at = (k >= 10 && k < 14) ? b : a;
        std::optional<double> range;
        if (rng.Uniform() < 0.7) range = rng.Uniform(0.05, 0.55);
        sweep.push_back({MakePose(at.x, at.y, start + k * DegToRad(15.0)), range});
      }
      InsertReadings(batch, sweep, sonar);
      for (const ConeReading& r : sweep) {
        InsertReading(single, r.sensor_pose, r.range_m, sonar);
        reference::ApplyReading(slow, r.sensor_pose, r.range_m, sonar);
      }
      for (int y = 0; y < geometry.height(); ++y) {
        for (int x = 0; x < geometry.width(); ++x) {
          ASSERT_EQ(batch.LogOdds({x, y}), single.LogOdds({x, y})) << x << "," << y;
          ASSERT_NEAR(batch.LogOdds({x, y}), slow.LogOdds({x, y}), 1e-9) << x << "," << y;
        }
      }
    }
  }
}

}  // namespace
}  // namespace nxtmap
