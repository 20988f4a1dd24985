#include "robot-client/hardware/wheel_degrees.h"

#include <gtest/gtest.h>

#include "common/angle.h"

namespace nxtmap::robot {
namespace {

// The NXT's 56 mm wheels, 0.12 m apart (the protocol's default capabilities).
constexpr double kDiameterM = 0.056;
constexpr double kTrackM = 0.12;

TEST(WheelDegreesTest, ARollOfOneCircumferenceIsOneTurn) {
  EXPECT_NEAR(WheelDegreesForDistance(kPi * kDiameterM, kDiameterM), 360.0, 1e-9);
  EXPECT_NEAR(WheelDegreesForDistance(0.1, kDiameterM), 204.6, 0.05);
  EXPECT_NEAR(WheelDegreesForDistance(-0.1, kDiameterM), -204.6, 0.05);
  EXPECT_EQ(WheelDegreesForDistance(0.0, kDiameterM), 0.0);
}

// A quarter turn rolls each wheel pi/2 x 0.06 m: 192.9 degrees, the right one forwards.
TEST(WheelDegreesTest, ATurnInPlaceRollsHalfTheTrackTimesTheAngle) {
  EXPECT_NEAR(WheelDegreesForTurn(kPi / 2, kTrackM, kDiameterM), 192.9, 0.05);
  EXPECT_NEAR(WheelDegreesForTurn(-kPi / 2, kTrackM, kDiameterM), -192.9, 0.05);
  // A whole turn rolls each wheel round the circle of the track: track / diameter turns.
  EXPECT_NEAR(WheelDegreesForTurn(2 * kPi, kTrackM, kDiameterM), kTrackM / kDiameterM * 360.0, 1e-9);
}

}  // namespace
}  // namespace nxtmap::robot
