#include "server/mapping/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/angle.h"

namespace nxtmap {
namespace {

constexpr MotionNoise kNoNoise{0.0, 0.0, 0.0, 0.0};

TEST(MotionModelTest, NoiselessStraightMoveFollowsTheMapHeading) {
  Rng rng(1);
  const Pose2 p = SampleMotion({1.0, 2.0, 0.5}, {0, 0, 0}, {0.3, 0, 0}, kNoNoise, rng);
  EXPECT_NEAR(p.x, 1.0 + 0.3 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 0.3 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(p.theta, 0.5, 1e-12);
}

TEST(MotionModelTest, NoiselessMoveIsRelativeToTheOdometryFrame) {
  // Odometry drove 0.3 m along its own heading (+y); the map's robot faces +x.
  Rng rng(1);
  const Pose2 p =
      SampleMotion({0, 0, 0}, {1.0, 1.0, kPi / 2}, {1.0, 1.3, kPi / 2}, kNoNoise, rng);
  EXPECT_NEAR(p.x, 0.3, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.0, 1e-12);
}

TEST(MotionModelTest, NoiselessTurnThenMove) {
  Rng rng(1);
  const Pose2 p = SampleMotion({0, 0, 0}, {0, 0, 0}, {0, 0.3, kPi / 2}, kNoNoise, rng);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 0.3, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);
}

TEST(MotionModelTest, PureRotationKeepsThePositionAndNormalises) {
  Rng rng(1);
  const Pose2 p = SampleMotion({0.2, 0.1, 3.0}, {0, 0, 0}, {0, 0, 1.0}, kNoNoise, rng);
  EXPECT_NEAR(p.x, 0.2, 1e-12);
  EXPECT_NEAR(p.y, 0.1, 1e-12);
  EXPECT_NEAR(p.theta, 4.0 - 2 * kPi, 1e-12);
  // Under epsilon the translation's direction is ignored (rot1 = 0): a jitter of the
  // odometry position does not become a turn.
  const Pose2 q = SampleMotion({0, 0, 0}, {0, 0, 0}, {0, 1e-9, 0.0}, kNoNoise, rng);
  EXPECT_NEAR(q.theta, 0.0, 1e-12);
}

TEST(MotionModelTest, DrawsThreeGaussiansFromTheGivenRng) {
  Rng a(7), b(7);
  SampleMotion({0, 0, 0}, {0, 0, 0}, {0.3, 0.1, 1.0}, MotionNoise{}, a);
  for (int i = 0; i < 3; ++i) b.Gaussian();
  EXPECT_EQ(a(), b());
}

struct Cloud {
  double mean_x = 0, mean_y = 0, sd_x = 0, sd_y = 0, mean_theta = 0, sd_theta = 0;
};

Cloud Sample(const Pose2& odom_to, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Pose2> poses;
  for (int i = 0; i < n; ++i) poses.push_back(SampleMotion({0, 0, 0}, {0, 0, 0}, odom_to, MotionNoise{}, rng));
  Cloud c;
  for (const Pose2& p : poses) {
    c.mean_x += p.x / n;
    c.mean_y += p.y / n;
    c.mean_theta += p.theta / n;
  }
  for (const Pose2& p : poses) {
    c.sd_x += (p.x - c.mean_x) * (p.x - c.mean_x) / (n - 1);
    c.sd_y += (p.y - c.mean_y) * (p.y - c.mean_y) / (n - 1);
    c.sd_theta += (p.theta - c.mean_theta) * (p.theta - c.mean_theta) / (n - 1);
  }
  c.sd_x = std::sqrt(c.sd_x);
  c.sd_y = std::sqrt(c.sd_y);
  c.sd_theta = std::sqrt(c.sd_theta);
  return c;
}

// Seed 3.2, Figure 3.4: tight after a straight move, spread out after a turn and a move.
TEST(MotionModelTest, StraightMoveSpreadsLessThanTurnThenMove) {
  constexpr int kSamples = 1000;
  const Cloud straight = Sample({0.3, 0, 0}, kSamples, 11);
  const Cloud turn = Sample({0, 0.3, kPi / 2}, kSamples, 12);
  // Means: the commanded end points (within a few standard errors).
  EXPECT_NEAR(straight.mean_x, 0.3, 0.001);
  EXPECT_NEAR(straight.mean_y, 0.0, 0.001);
  EXPECT_NEAR(turn.mean_x, 0.0, 0.002);
  EXPECT_NEAR(turn.mean_y, 0.3, 0.001);
  EXPECT_NEAR(turn.mean_theta, kPi / 2, 0.005);
  // Along-track: a few percent of 0.3 m (C = 1.5 %: sd ~ 4.5 mm).
  EXPECT_GT(straight.sd_x, 0.003);
  EXPECT_LT(straight.sd_x, 0.006);
  // Cross-track: the straight move is tight (B only: ~0.5 mm); after the turn the heading
  // error (~1.7 degrees) swings the 0.3 m into ~9 mm.
  EXPECT_LT(straight.sd_y, 0.001);
  EXPECT_GT(turn.sd_x, 0.007);
  EXPECT_LT(turn.sd_x, 0.011);
  EXPECT_GT(turn.sd_x, 5.0 * straight.sd_y);
  // A 90 degree turn errs by up to ~5 degrees: 3 sigma in [4, 6] degrees.
  EXPECT_GT(3.0 * turn.sd_theta, DegToRad(4.0));
  EXPECT_LT(3.0 * turn.sd_theta, DegToRad(6.0));
  EXPECT_LT(straight.sd_theta, DegToRad(0.5));
}

}  // namespace
}  // namespace nxtmap
