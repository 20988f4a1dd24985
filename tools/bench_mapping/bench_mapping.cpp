// Benchmarks of one sweep of the map set: 23 readings weighted and applied to
// every map, then resampling. Run by hand from a Release build:
//   bench_mapping --benchmark_counters_tabular=true
// Targets: the fast sweep >= 50x the literal seed loops (100 maps, 1.6 m arena, 2 cm), and
// 1,000 maps on 10 m x 10 m at 2 cm under 50 ms on one core with peak RSS under 300 MB.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "common/angle.h"
#include "common/rng.h"
#include "server/mapping/particle_set.h"
#include "server/mapping/resampling.h"
#include "server/mapping/sonar_inserter.h"
#include "server/mapping/testing/box_sweep.h"
#include "server/mapping/testing/reference_models.h"

namespace nxtmap {
namespace {

using test_data::BoxSweep;

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// A set after the first sweep and one move, ready for the benchmarked sweep.
struct Scenario {
  ParticleSet set;
  std::vector<SonarReading> readings;
};

Scenario MakeScenario(int maps, double side_m, SimdLevel simd = SimdLevel::kBest,
                      SonarModelKind model = SonarModelKind::kSeedCone) {
  ParticleSetOptions options;
  options.map_count = maps;
  options.sonar_model = model;
  if (model == SonarModelKind::kBeam) {
    options.resampling.method = ResamplingMethod::kSystematic;
    options.sweep_turn_noise = 1.0;
  }
  options.simd_level = simd;
  options.grid.width_m = side_m;
  options.grid.height_m = side_m;
  Scenario s{ParticleSet(GridGeometry::Centred({0, 0}, options.grid), {0, 0, 0}, {0, 0, 0}, options),
             BoxSweep({0.1, 0.005, 0.01}, {0.1, 0, 0})};
  Rng rng(1);
  s.set.ApplyFirstSweep(BoxSweep({0, 0, 0}, {0, 0, 0}));
  s.set.ApplyMotion({0.1, 0, 0}, rng);
  return s;
}

void FastSweep(benchmark::State& state, int maps, double side_m,
               SimdLevel simd = SimdLevel::kBest, SonarModelKind model = SonarModelKind::kSeedCone) {
  if (!CpuRuns(simd)) {
    state.SkipWithError("this CPU (or build) does not run that SimdLevel");
    return;
  }
  const Scenario base = MakeScenario(maps, side_m, simd, model);
  ParticleSet set = base.set;
  Rng rng(2);
  // One sweep untimed, as a running session has had: its clones and the resampling give the
  // tile pool the blocks that every later sweep recycles.
  set.ProcessSweep(base.readings, rng);
  for (auto _ : state) {
    state.PauseTiming();
    set = base.set;  // every iteration starts from the same maps (tiles shared, as after resampling)
    state.ResumeTiming();
    set.ProcessSweep(base.readings, rng);
    benchmark::DoNotOptimize(set.BestIndex());
  }
  state.counters["maps"] = maps;
  state.counters["peak_rss_MB"] = PeakRssMb();
}

// The literal seed loops (whole-grid Algorithms 3 and 4) over every map, then Algorithm 5.
void ReferenceSweep(benchmark::State& state, int maps, double side_m) {
  const Scenario base = MakeScenario(maps, side_m);
  const ParticleSetOptions& o = base.set.options();
  Rng rng(2);
  for (auto _ : state) {
    state.PauseTiming();
    ParticleSet set = base.set;
    state.ResumeTiming();
    std::vector<double> weights(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
      double sum = 0.0;
      int n = 0;
      for (const SonarReading& r : base.readings) {
        if (IsNoEcho(r.range_m, o.sonar)) continue;
        sum += reference::WeightReading(set[i].grid, set.ReadingSensorPose(i, r), *r.range_m,
                                        o.weighting.sigma_m);
        ++n;
      }
      weights[i] = n > 0 ? sum / n : 0.0;
      set.mutable_particle(i).weight = weights[i];
    }
    for (std::size_t i = 0; i < set.size(); ++i) {
      for (const SonarReading& r : base.readings) {
        reference::ApplyReading(set.mutable_particle(i).grid, set.ReadingSensorPose(i, r), r.range_m,
                                o.sonar);
      }
    }
    set.Resample(rng);
    benchmark::DoNotOptimize(set.BestIndex());
    state.PauseTiming();
    set = ParticleSet(base.set);  // destroy outside the timing
    state.ResumeTiming();
  }
  state.counters["maps"] = maps;
  state.counters["peak_rss_MB"] = PeakRssMb();
}

void BM_ArenaSweep100_Fast(benchmark::State& state) { FastSweep(state, 100, 1.6); }
void BM_ArenaSweep100_Reference(benchmark::State& state) { ReferenceSweep(state, 100, 1.6); }
void BM_FlatSweep1000_Fast(benchmark::State& state) { FastSweep(state, 1000, 10.0); }
// The default preset's beam model (docs/sensor_model.md): scan matching, the sweep's
// likelihood, the free raster and the arcs, on the same readings.
void BM_ArenaSweep100_Beam(benchmark::State& state) {
  FastSweep(state, 100, 1.6, SimdLevel::kBest, SonarModelKind::kBeam);
}
void BM_ArenaSweep1000_Beam(benchmark::State& state) {
  FastSweep(state, 1000, 1.6, SimdLevel::kBest, SonarModelKind::kBeam);
}
void BM_FlatSweep1000_Beam(benchmark::State& state) {
  FastSweep(state, 1000, 10.0, SimdLevel::kBest, SonarModelKind::kBeam);
}
// The same sweep with each of the inserter's inner loops (the maps are the same).
void BM_FlatSweep1000_Scalar(benchmark::State& state) {
  FastSweep(state, 1000, 10.0, SimdLevel::kScalar);
}
void BM_FlatSweep1000_Avx2(benchmark::State& state) { FastSweep(state, 1000, 10.0, SimdLevel::kAvx2); }
void BM_FlatSweep1000_Avx512(benchmark::State& state) {
  FastSweep(state, 1000, 10.0, SimdLevel::kAvx512);
}

BENCHMARK(BM_ArenaSweep100_Fast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArenaSweep100_Reference)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FlatSweep1000_Fast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArenaSweep100_Beam)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArenaSweep1000_Beam)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlatSweep1000_Beam)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlatSweep1000_Scalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlatSweep1000_Avx2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlatSweep1000_Avx512)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace nxtmap

BENCHMARK_MAIN();
