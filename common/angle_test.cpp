#include "common/angle.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

TEST(AngleTest, NormaliseKeepsRangeHalfOpen) {
  EXPECT_DOUBLE_EQ(NormaliseAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(NormaliseAngle(-kPi), kPi);
  EXPECT_NEAR(NormaliseAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(NormaliseAngle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(NormaliseAngle(-2 * kPi - 0.1), -0.1, 1e-12);
  EXPECT_DOUBLE_EQ(NormaliseAngle(0.0), 0.0);
}

TEST(AngleTest, NormaliseOverManyTurnsStaysInRange) {
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double n = NormaliseAngle(a);
    EXPECT_GT(n, -kPi);
    EXPECT_LE(n, kPi);
    EXPECT_NEAR(std::cos(n), std::cos(a), 1e-9);
    EXPECT_NEAR(std::sin(n), std::sin(a), 1e-9);
  }
}

TEST(AngleTest, DiffTakesShortWayRound) {
  EXPECT_NEAR(AngleDiff(DegToRad(170), DegToRad(-170)), DegToRad(-20), 1e-12);
  EXPECT_NEAR(AngleDiff(DegToRad(-170), DegToRad(170)), DegToRad(20), 1e-12);
  EXPECT_NEAR(RadToDeg(DegToRad(15)), 15.0, 1e-12);
}

}  // namespace
}  // namespace nxtmap
