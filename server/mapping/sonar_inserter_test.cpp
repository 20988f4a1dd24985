#include "server/mapping/sonar_inserter.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/rng.h"
#include "server/mapping/testing/reference_models.h"

namespace nxtmap {
namespace {

const SonarOptions kSonar;

// kScalar and every wider level this CPU runs.
std::vector<SimdLevel> RunnableLevels() {
  std::vector<SimdLevel> levels;
  for (const SimdLevel l : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (CpuRuns(l)) levels.push_back(l);
  }
  return levels;
}

// The cells' bits (float cells widen to double exactly): equal bits, equal maps.
std::vector<std::uint64_t> CellBits(const OccupancyGrid& grid) {
  std::vector<std::uint64_t> bits;
  for (int y = 0; y < grid.geometry().height(); ++y) {
    for (int x = 0; x < grid.geometry().width(); ++x) {
      bits.push_back(std::bit_cast<std::uint64_t>(grid.LogOdds({x, y})));
    }
  }
  return bits;
}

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
  for (int trial = 0; trial < 6 * static_cast<int>(RunnableLevels().size()); ++trial) {
    const SimdLevel level = RunnableLevels()[static_cast<std::size_t>(trial / 6)];
    const SonarOptions& sonar = sonars[trial % 6];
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
      const ConeReading reading{sensor, range};
      InsertReadings(fast, {&reading, 1}, sonar, level);
      reference::ApplyReading(slow, sensor, range, sonar);
    }
    for (int y = 0; y < geometry.height(); ++y) {
      for (int x = 0; x < geometry.width(); ++x) {
        ASSERT_NEAR(fast.LogOdds({x, y}), slow.LogOdds({x, y}), 1e-9)
            << x << "," << y << " level " << static_cast<int>(level);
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

// The wide inner loops (AVX2, AVX-512) against the one-cell loop, bit for bit: sweeps in
// place and moving readings, narrow to very wide cones, grids whose rows end mid-block
// and mid-tile, sensors near and beyond the edges, cells on the sensor's own row and column.
TEST(SonarInserterTest, EveryLevelGivesTheSameCellsBitForBit) {
  const std::vector<SimdLevel> levels = RunnableLevels();
  if (levels.size() < 2) GTEST_SKIP() << "this CPU runs only the one-cell loop";
  Rng rng(4242);
  SonarOptions narrow = kSonar, wide = kSonar, widest = kSonar, far = kSonar;
  narrow.half_angle_rad = DegToRad(3.0);
  wide.half_angle_rad = DegToRad(85.0);
  widest.half_angle_rad = DegToRad(120.0);
  far.range_m = 2.5;  // rows of more than a tile and of several blocks
  const GridGeometry geometries[] = {GridGeometry(Vec2{-0.5, -0.4}, 0.02, 67, 45),
                                     GridGeometry(Vec2{-1.0, -1.0}, 0.02, 100, 100),
                                     GridGeometry(Vec2{-3.01, -2.97}, 0.05, 123, 117)};
  int cells_changed = 0;
  for (const GridGeometry& geometry : geometries) {
    for (const SonarOptions& sonar : {kSonar, narrow, wide, widest, far}) {
      OccupancyGrid prior(geometry);
      for (int i = 0; i < 200; ++i) {
        prior.SetLogOdds({static_cast<int>(rng.UniformIndex(static_cast<std::uint64_t>(geometry.width()))),
                          static_cast<int>(rng.UniformIndex(static_cast<std::uint64_t>(geometry.height())))},
                         rng.Uniform(-25.0, 25.0));  // some at the bound
      }
      std::vector<ConeReading> readings;
      for (int k = 0; k < 30; ++k) {
        // Runs in place (shared apex), at cell centres (the sensor's own cell), and anywhere.
        Vec2 at{rng.Uniform(-1.2, 1.2), rng.Uniform(-1.2, 1.2)};
        if (k % 10 < 5 && !readings.empty()) at = {readings.back().sensor_pose.x, readings.back().sensor_pose.y};
        if (k % 10 == 7) at = geometry.CellCentre({geometry.width() / 2, geometry.height() / 3});
        std::optional<double> range;
        if (rng.Uniform() < 0.75) range = rng.Uniform(0.0, sonar.range_m * 1.1);
        readings.push_back({MakePose(at.x, at.y, rng.Uniform(-kPi, kPi)), range});
      }
      OccupancyGrid scalar = prior;
      InsertReadings(scalar, readings, sonar, SimdLevel::kScalar);
      const std::vector<std::uint64_t> expected = CellBits(scalar);
      const std::vector<std::uint64_t> before = CellBits(prior);
      for (std::size_t i = 0; i < expected.size(); ++i) cells_changed += expected[i] != before[i];
      for (const SimdLevel level : levels) {
        OccupancyGrid wide_grid = prior;
        InsertReadings(wide_grid, readings, sonar, level);
        ASSERT_EQ(CellBits(wide_grid), expected) << "level " << static_cast<int>(level);
        EXPECT_EQ(wide_grid.TouchedTileCount(), scalar.TouchedTileCount());
      }
    }
  }
  EXPECT_GT(cells_changed, 10000);  // the sweeps did update many cells
}

}  // namespace
}  // namespace nxtmap
