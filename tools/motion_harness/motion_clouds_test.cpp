#include "tools/motion_harness/motion_clouds.h"

#include <gtest/gtest.h>

#include "common/angle.h"

namespace nxtmap::tools {
namespace {

TEST(MotionCloudsTest, StraightMoveSpreadsLessThanTurnThenMove) {
  Rng rng(1);
  const MotionNoise noise;
  const std::vector<Movement> moves = SeedMovements();
  const Cloud straight = SampleCloud(moves[0], 1000, noise, rng);
  const Cloud turn = SampleCloud(moves[1], 1000, noise, rng);
  // Means at the nominal ends (within 4 standard errors).
  EXPECT_NEAR(straight.spread.mean_x_m, 0.3, 4 * straight.spread.sd_x_m / std::sqrt(1000.0));
  EXPECT_NEAR(straight.spread.mean_y_m, 0.0, 4 * straight.spread.sd_y_m / std::sqrt(1000.0));
  EXPECT_NEAR(turn.spread.mean_x_m, 0.0, 4 * turn.spread.sd_x_m / std::sqrt(1000.0));
  EXPECT_NEAR(turn.spread.mean_y_m, 0.3, 4 * turn.spread.sd_y_m / std::sqrt(1000.0));
  EXPECT_NEAR(turn.spread.mean_theta_rad, DegToRad(90.0), DegToRad(0.5));
  // Across the path the turn spreads much more (its heading error swings the whole move).
  EXPECT_GT(turn.spread.sd_x_m, 3.0 * straight.spread.sd_y_m);
  EXPECT_GT(turn.spread.sd_theta_rad, 3.0 * straight.spread.sd_theta_rad);
  // The default noise: a 90 degree turn errs by up to about 5 degrees (3 sigma).
  EXPECT_NEAR(RadToDeg(turn.spread.sd_theta_rad) * 3.0, 5.0, 0.75);
}

TEST(MotionCloudsTest, SpreadOfKnownPoses) {
  const std::vector<Pose2> poses{MakePose(1.0, 0.0, kPi - 0.1), MakePose(3.0, 2.0, -kPi + 0.1)};
  const Spread s = SpreadOf(poses, kPi);
  EXPECT_DOUBLE_EQ(s.mean_x_m, 2.0);
  EXPECT_DOUBLE_EQ(s.mean_y_m, 1.0);
  EXPECT_NEAR(s.sd_x_m, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::abs(AngleDiff(s.mean_theta_rad, kPi)), 0.0, 1e-12);  // across +/-pi
  EXPECT_NEAR(s.sd_theta_rad, std::sqrt(0.02), 1e-12);
}

TEST(MotionCloudsTest, SameSeedSameCloud) {
  Rng a(5), b(5);
  const Cloud ca = SampleCloud(SeedMovements()[1], 50, MotionNoise{}, a);
  const Cloud cb = SampleCloud(SeedMovements()[1], 50, MotionNoise{}, b);
  EXPECT_EQ(ca.ends, cb.ends);
  EXPECT_NE(FormatSpread(ca).find("turn 90 deg + 0.3 m"), std::string::npos);
  EXPECT_NE(FormatSpread(ca).find("n=50"), std::string::npos);
}

}  // namespace
}  // namespace nxtmap::tools
