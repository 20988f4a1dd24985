#include "server/mapping/beam_model.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

TEST(BeamModelTest, TrueRangeUndoesTheCalibration) {
  const BeamModelOptions o;
  // 0.976 x 1 m + 0.019 m is what the sensor reports for a wall 1 m away.
  ASSERT_TRUE(TrueRange(0.995, o).has_value());
  EXPECT_NEAR(*TrueRange(0.995, o), 1.0, 1e-12);
  EXPECT_FALSE(TrueRange(std::nullopt, o).has_value());
  EXPECT_FALSE(TrueRange(2.54, o).has_value());  // the sensor's 255: nothing
  EXPECT_FALSE(TrueRange(0.05, o).has_value());  // inside the minimum range
  EXPECT_TRUE(TrueRange(0.09, o).has_value());
}

TEST(BeamModelTest, FreeSpaceEndsBeforeTheSurfaceBandAndInsideTheCone) {
  const BeamModelOptions o;
  const std::optional<double> r = 1.0;
  const double end = FreeEnd(r, o);
  EXPECT_NEAR(end, 1.0 - o.band_sigmas * (0.017 + 0.01), 1e-12);
  EXPECT_DOUBLE_EQ(FreeLogOdds(0.5, 0.0, r, o), o.free_log_odds);
  EXPECT_EQ(FreeLogOdds(end + 0.001, 0.0, r, o), 0.0);
  EXPECT_EQ(FreeLogOdds(0.5, o.half_angle_rad + 0.01, r, o), 0.0);
  // The edge of the cone says less than its axis.
  EXPECT_GT(FreeLogOdds(0.5, 0.9 * o.half_angle_rad, r, o), o.free_log_odds);
  EXPECT_LT(FreeLogOdds(0.5, 0.9 * o.half_angle_rad, r, o), 0.0);
}

TEST(BeamModelTest, NoEchoIsWeakerFreeSpaceThatFadesPastTheReliableRange) {
  const BeamModelOptions o;
  EXPECT_DOUBLE_EQ(FreeLogOdds(0.5, 0.0, std::nullopt, o), o.free_log_odds * o.no_echo_free_fraction);
  EXPECT_DOUBLE_EQ(FreeLogOdds(1.5, 0.0, std::nullopt, o), o.free_log_odds * o.no_echo_free_fraction);
  const double mid = 0.5 * (o.reliable_range_m + o.max_range_m);
  EXPECT_NEAR(FreeLogOdds(mid, 0.0, std::nullopt, o), 0.5 * o.free_log_odds * o.no_echo_free_fraction, 1e-12);
  EXPECT_EQ(FreeLogOdds(o.max_range_m, 0.0, std::nullopt, o), 0.0);
}

TEST(BeamModelTest, ArcProfilePeaksAtTheRangeAndWidensWithIt) {
  const BeamModelOptions o;
  EXPECT_DOUBLE_EQ(ArcProfile(1.0, 1.0, o), 1.0);
  EXPECT_EQ(ArcProfile(1.0 + 1.01 * o.band_sigmas * RangeSigma(1.0, o), 1.0, o), 0.0);
  EXPECT_GT(RangeSigma(2.0, o), RangeSigma(0.5, o));
  // 2 cm off the range is inside the band at 2 m, outside it at 0.5 m.
  EXPECT_GT(ArcProfile(2.02, 2.0, o), 0.0);
  EXPECT_EQ(ArcProfile(0.52, 0.5, o), 0.0);
}

}  // namespace
}  // namespace nxtmap
