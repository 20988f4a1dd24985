#include "server/app/host/sweep_stats.h"

#include <gtest/gtest.h>

namespace nxtmap::host {
namespace {

TEST(SweepStatsTest, WeightsAreScaledSoThatAnEvenSetIsOne) {
  const SweepStat even = MakeSweepStat(3, true, {2.0, 2.0, 2.0, 2.0}, 4.0, {}, {}, std::nullopt);
  EXPECT_DOUBLE_EQ(even.largest_weight_x_n, 1.0);
  EXPECT_DOUBLE_EQ(even.smallest_weight_x_n, 1.0);
  const SweepStat skewed = MakeSweepStat(3, true, {0.7, 0.1, 0.1, 0.1}, 1.9, {}, {}, std::nullopt);
  EXPECT_NEAR(skewed.largest_weight_x_n, 2.8, 1e-12);
  EXPECT_NEAR(skewed.smallest_weight_x_n, 0.4, 1e-12);
  EXPECT_EQ(skewed.sweep, 3);
  EXPECT_DOUBLE_EQ(skewed.effective_sample_size, 1.9);
  EXPECT_FALSE(skewed.filter_error_m.has_value());
}

TEST(SweepStatsTest, NoWeightsMeanAnEvenSet) {
  const SweepStat first = MakeSweepStat(0, false, {}, 0.0, {}, {}, std::nullopt);
  EXPECT_DOUBLE_EQ(first.largest_weight_x_n, 1.0);
  EXPECT_FALSE(first.weighted);
}

TEST(SweepStatsTest, PathErrorsAreDistancesToTheTruth) {
  const SweepStat s = MakeSweepStat(1, true, {1.0}, 1.0, {1.0, 1.0, 0.3}, {4.0, 3.0, 0.0}, Pose2{1.0, -1.0, 0.0});
  ASSERT_TRUE(s.filter_error_m && s.odometry_error_m);
  EXPECT_DOUBLE_EQ(*s.filter_error_m, 2.0);
  EXPECT_DOUBLE_EQ(*s.odometry_error_m, 5.0);
}

}  // namespace
}  // namespace nxtmap::host
