// DriveTiming's pure functions (nxt_drive.h): when the drive's clock paces the brick, the
// last stretch's power and length, the command delay, and what is learned from runs and
// landings.

#include "robot-client/nxt/nxt_drive.h"

#include <gtest/gtest.h>

namespace nxtmap::nxt {
namespace {

using std::chrono::milliseconds;

DriveTiming Link(Duration round_trip, Duration poll_interval) {
  DriveTiming t;
  t.round_trip = round_trip;
  t.poll_interval = poll_interval;
  return t;
}

TEST(DriveTimingTest, ABluetoothRoundTripPacesAClockThatSeesNoneDoesNot) {
  // 90 ms round trips, polled every 200 ms: the brick's time is ours.
  EXPECT_TRUE(ClockPacesBrick(Link(milliseconds(90), milliseconds(200))));
  // A simulated brick answering in 0.1 ms while the loop sleeps 20 ms between polls: not.
  EXPECT_FALSE(ClockPacesBrick(Link(std::chrono::microseconds(100), milliseconds(20))));
  EXPECT_FALSE(ClockPacesBrick(Link(Duration::zero(), milliseconds(50))));
  // The poll interval is never taken for less than the poll's two round trips.
  EXPECT_EQ(PollInterval(Link(milliseconds(90), milliseconds(20))), milliseconds(180));
}

TEST(DriveTimingTest, UnpacedTheLastStretchIsSlowedToTwoDegreesAPoll) {
  DriveTiming paced = Link(milliseconds(90), milliseconds(200));
  EXPECT_EQ(ApproachPower(paced, 10), 10);
  DriveTiming unpaced = Link(Duration::zero(), milliseconds(100));
  // 7.2 deg/s per percent: at 10, 7.2 degrees a poll; at 2, 1.4.
  EXPECT_EQ(ApproachPower(unpaced, 10), 2);
  const double stride_deg = SpeedDegPerS(unpaced, ApproachPower(unpaced, 10)) * 0.1;
  EXPECT_LE(stride_deg, drive_timing::kMaxBlindStrideDeg);
}

TEST(DriveTimingTest, TheLastStretchCoversTwoPollsAndTheDelaysAtApproachSpeed) {
  const DriveTiming t = Link(milliseconds(90), milliseconds(200));
  // 72 deg/s x (2 x 0.2 + 2 x 0.09) s + 5 = 46.8 degrees.
  EXPECT_NEAR(ApproachDegrees(t, 10), 46.76, 1e-9);
}

TEST(DriveTimingTest, SpeedIsLearnedFromTheSumsOfCleanSteps) {
  DriveTiming t;
  // Steps of 29 and 30 degrees (rounded counts) over 0.08 s at power 50: 7.4 deg/s/%.
  for (int i = 0; i < 40; ++i) LearnSpeed(t, i % 2 == 0 ? 29.0 : 30.0, 50 * 0.08);
  EXPECT_NEAR(t.speed_per_power, 29.5 / 4.0, 0.02);
  EXPECT_NEAR(SpeedDegPerS(t, 10), 73.75, 0.2);
}

TEST(DriveTimingTest, CommandsLandAPollLateUntilALandingIsLearnedUnpaced) {
  DriveTiming unpaced = Link(Duration::zero(), milliseconds(50));
  EXPECT_DOUBLE_EQ(CommandExtraS(unpaced), 0.05);
  LearnLanding(unpaced, 0.03);  // the first landing is taken as it is
  EXPECT_DOUBLE_EQ(CommandExtraS(unpaced), 0.03);
  LearnLanding(unpaced, 0.04);
  EXPECT_NEAR(CommandExtraS(unpaced), 0.03 + drive_timing::kLearningGain * 0.01, 1e-12);
  // Paced, only the brake's own roll is learned, and a wild landing only up to half a
  // round trip.
  DriveTiming paced = Link(milliseconds(90), milliseconds(200));
  EXPECT_DOUBLE_EQ(CommandExtraS(paced), 0.0);
  LearnLanding(paced, 1.0);
  EXPECT_NEAR(CommandExtraS(paced), drive_timing::kLearningGain * 0.045, 1e-12);
}

}  // namespace
}  // namespace nxtmap::nxt
