#include "server/mapping/resampling.h"

#include <algorithm>
#include <numeric>

#include "common/check.h"

namespace nxtmap {

double EffectiveSampleSize(std::span<const double> weights) {
  double sum = 0.0, sum_sq = 0.0;
  for (double w : weights) {
    NXTMAP_CHECK(w >= 0.0, "weights must be non-negative");
    sum += w;
    sum_sq += w * w;
  }
  if (sum <= 0.0) return static_cast<double>(weights.size());
  return sum * sum / sum_sq;
}

// Seed Algorithm 5 (docs/algorithms.md "Resampling").
ResampleResult ThresholdResample(std::span<const double> weights, double threshold) {
  const std::size_t n = weights.size();
  ResampleResult result;
  result.source.resize(n);
  std::iota(result.source.begin(), result.source.end(), std::size_t{0});
  std::stable_sort(result.source.begin(), result.source.end(),
                   [&](std::size_t a, std::size_t b) { return weights[a] > weights[b]; });
  std::size_t k = 0;
  while (k < n && weights[result.source[k]] > threshold) ++k;
  if (k > 0 && k < n) {
    for (std::size_t i = k; i < n; ++i) result.source[i] = result.source[(i - k) % k];
    result.resampled = true;
  }
  return result;
}

// Low-variance sampler (Thrun et al. 2005, Table 4.4) on the normalised weights.
ResampleResult SystematicResample(std::span<const double> weights, double min_effective_fraction,
                                  Rng& rng) {
  const std::size_t n = weights.size();
  ResampleResult result;
  result.source.resize(n);
  std::iota(result.source.begin(), result.source.end(), std::size_t{0});
  if (n == 0) return result;
  const double n_eff = EffectiveSampleSize(weights);
  if (!(n_eff < min_effective_fraction * static_cast<double>(n))) return result;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  const double step = 1.0 / static_cast<double>(n);
  const double r = rng.Uniform() * step;
  std::size_t j = 0;
  double cumulative = weights[0] / total;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = r + static_cast<double>(i) * step;
    // Zero-weight maps are never chosen, even for u = 0.
    while (j + 1 < n && (u > cumulative || weights[j] <= 0.0)) cumulative += weights[++j] / total;
    result.source[i] = j;
  }
  result.resampled = true;
  return result;
}

ResampleResult Resample(std::span<const double> weights, const ResamplingOptions& options,
                        Rng& rng) {
  switch (options.method) {
    case ResamplingMethod::kSeedThreshold:
      return ThresholdResample(weights, options.threshold);
    case ResamplingMethod::kSystematic:
      return SystematicResample(weights, options.min_effective_fraction, rng);
  }
  NXTMAP_CHECK(false, "unknown resampling method");
  return {};
}

}  // namespace nxtmap
