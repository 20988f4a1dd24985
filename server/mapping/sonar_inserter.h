#pragma once
// Applies sonar readings to an occupancy grid (seed Algorithm 4, APPLY_READING). The result
// equals the seed's whole-grid loop, reading after reading, but only the cells within the
// readings' reach are visited, and only tiles that get an update are written.

#include <optional>
#include <span>

#include "common/pose2.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"

namespace nxtmap {

// One reading as the inserter sees it: the sensor's pose (position and acoustic axis) and
// the range (nullopt = no echo).
struct ConeReading {
  Pose2 sensor_pose;
  std::optional<double> range_m;
};

// Adds ConeLogOddsUpdate of every grid cell whose centre lies in the cone of a reading
// `range_m` (nullopt = no echo) taken from `sensor_pose` (position and acoustic axis).
// Cells outside the cone, and tiles that hold none of its cells, are left untouched.
void InsertReading(OccupancyGrid& grid, const Pose2& sensor_pose,
                   const std::optional<double>& range_m, const SonarOptions& options);

// Which inner loops the inserter runs: one cell at a time, four (AVX2) or eight (AVX-512)
// when this build has them (x86-64 with GCC). All give the same cells, bit for bit; kBest
// is the widest the CPU runs.
enum class SimdLevel { kBest, kScalar, kAvx2, kAvx512 };

// Whether this build has `level`'s loops and the CPU runs them (kScalar and kBest: always).
bool CpuRuns(SimdLevel level);
SimdLevel BestSimdLevel();

// InsertReading of every reading, in order, with the same cells as a result. Consecutive
// readings taken from the same sensor position (a sweep turning in place) share each
// cell's distance and bearing, computed once for all of them. `level` must be one the CPU
// runs (CpuRuns).
void InsertReadings(OccupancyGrid& grid, std::span<const ConeReading> readings,
                    const SonarOptions& options, SimdLevel level = SimdLevel::kBest);

}  // namespace nxtmap
