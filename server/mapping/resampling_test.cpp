#include "server/mapping/resampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace nxtmap {
namespace {

using Sources = std::vector<std::size_t>;

TEST(ResamplingTest, SeedThresholdCopiesTheMapsAboveCircularly) {
  const std::vector<double> w{0.1, 0.9, 0.8, 0.2, 0.75};
  const ResampleResult r = ThresholdResample(w, kResampleThreshold);
  EXPECT_TRUE(r.resampled);
  // Sorted: 1 (0.9), 2 (0.8), 4 (0.75) pass; slots 3 and 4 copy slots 0 and 1.
  EXPECT_EQ(r.source, (Sources{1, 2, 4, 1, 2}));
}

TEST(ResamplingTest, NothingResampledWhenNoMapPasses) {
  const std::vector<double> w{0.3, 0.7, 0.1, 0.5};  // 0.7 is not above 0.7
  const ResampleResult r = ThresholdResample(w, kResampleThreshold);
  EXPECT_FALSE(r.resampled);
  EXPECT_EQ(r.source, (Sources{1, 3, 0, 2}));  // only reordered, as the seed sorts
}

TEST(ResamplingTest, NothingResampledWhenEveryMapPasses) {
  const std::vector<double> w{0.8, 0.95, 0.71};
  const ResampleResult r = ThresholdResample(w, kResampleThreshold);
  EXPECT_FALSE(r.resampled);
  Sources sorted = r.source;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (Sources{0, 1, 2}));
}

TEST(ResamplingTest, SortIsStableForEqualWeights) {
  const std::vector<double> w{0.9, 0.2, 0.9, 0.2};
  EXPECT_EQ(ThresholdResample(w, kResampleThreshold).source, (Sources{0, 2, 0, 2}));
}

TEST(ResamplingTest, EffectiveSampleSize) {
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>{0.2, 0.2, 0.2, 0.2}), 4.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>{0.0, 0.6, 0.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>{0.0, 0.0, 0.0}), 3.0);  // no evidence
  EXPECT_NEAR(EffectiveSampleSize(std::vector<double>{0.7, 0.1, 0.1, 0.1}), 1.0 / 0.52, 1e-12);
}

TEST(ResamplingTest, SystematicKeepsAHealthySetAndDrawsNothing) {
  Rng a(5), b(5);
  const std::vector<double> w{0.3, 0.25, 0.2, 0.25};
  const ResampleResult r = SystematicResample(w, 0.5, a);
  EXPECT_FALSE(r.resampled);
  EXPECT_EQ(r.source, (Sources{0, 1, 2, 3}));
  EXPECT_EQ(a(), b());
}

TEST(ResamplingTest, SystematicCopiesInProportionToWeight) {
  Rng rng(3);
  const std::vector<double> w{0.7, 0.1, 0.1, 0.1};  // N_eff = 1.9 < 0.5 * 4
  for (int trial = 0; trial < 50; ++trial) {
    const ResampleResult r = SystematicResample(w, 0.5, rng);
    ASSERT_TRUE(r.resampled);
    ASSERT_TRUE(std::is_sorted(r.source.begin(), r.source.end()));
    const auto zeros = std::count(r.source.begin(), r.source.end(), 0u);
    // Low variance: map 0 gets floor or ceil of N * 0.7 = 2.8 copies.
    ASSERT_TRUE(zeros == 2 || zeros == 3) << zeros;
  }
  const std::vector<double> degenerate{0.0, 0.0, 0.4, 0.0};
  EXPECT_EQ(SystematicResample(degenerate, 0.5, rng).source, (Sources{2, 2, 2, 2}));
}

TEST(ResamplingTest, SystematicWithNoEvidenceKeepsEverything) {
  Rng rng(3);
  const std::vector<double> w{0.0, 0.0, 0.0};
  EXPECT_FALSE(SystematicResample(w, 0.99, rng).resampled);
}

TEST(ResamplingTest, DispatchOnOptions) {
  Rng rng(1);
  const std::vector<double> w{0.1, 0.9};
  EXPECT_EQ(Resample(w, ResamplingOptions{}, rng).source, (Sources{1, 1}));
  ResamplingOptions systematic;
  systematic.method = ResamplingMethod::kSystematic;
  systematic.min_effective_fraction = 0.9;  // N_eff = 1.22 < 1.8
  EXPECT_TRUE(Resample(w, systematic, rng).resampled);
}

}  // namespace
}  // namespace nxtmap
