#pragma once
// Resampling of the map set (docs/algorithms.md "Resampling"). The default is the seed's
// threshold method (seed Algorithm 5); the option is systematic (low-variance) resampling
// on normalised weights when the effective sample size falls below a fraction of N
// (seed 003; GMapping). Both work on weights and return which map each slot copies, so the
// caller's maps (copy-on-write grids) are copied by the caller.

#include <cstddef>
#include <span>
#include <vector>

#include "common/rng.h"

namespace nxtmap {

// Seed 3.2: "A threshold of 0.7 was found to be effective."
inline constexpr double kResampleThreshold = 0.7;

enum class ResamplingMethod { kSeedThreshold, kSystematic };

struct ResamplingOptions {
  ResamplingMethod method = ResamplingMethod::kSeedThreshold;
  double threshold = kResampleThreshold;   // kSeedThreshold: weights above it survive
  double min_effective_fraction = 0.5;     // kSystematic: resample when N_eff < this * N
};

struct ResampleResult {
  // New slot i takes a copy of old map source[i]; source.size() == weights.size().
  std::vector<std::size_t> source;
  // False when every slot keeps its own map's content (maybe reordered).
  bool resampled = false;
};

// N_eff = 1 / sum(w_i^2) over normalised weights; N when every weight is 0 (no evidence
// counts as uniform). Weights must be >= 0.
double EffectiveSampleSize(std::span<const double> weights);

// Seed Algorithm 5: order the maps by weight, descending (stable); k = number above
// `threshold`; if 0 < k < N, slot i >= k copies slot (i - k) mod k. The order is applied
// even when nothing is resampled, as in the seed; nothing is copied when no map or every
// map passes the threshold.
ResampleResult ThresholdResample(std::span<const double> weights, double threshold);

// Low-variance resampling (Thrun et al. 2005, Table 4.4) when N_eff < fraction * N; one
// Uniform() draw from `rng` when it resamples, none otherwise. Slots stay in source order.
ResampleResult SystematicResample(std::span<const double> weights, double min_effective_fraction,
                                  Rng& rng);

// Dispatches on options.method.
ResampleResult Resample(std::span<const double> weights, const ResamplingOptions& options,
                        Rng& rng);

}  // namespace nxtmap
