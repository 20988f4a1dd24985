#include "common/fake_clock.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

using namespace std::chrono_literals;

TEST(FakeClockTest, MovesOnlyWhenTold) {
  FakeClock clock;
  const TimePoint t0 = clock.Now();
  EXPECT_EQ(clock.Now(), t0);
  clock.SleepFor(1500ms);
  EXPECT_DOUBLE_EQ(ToSeconds(clock.Now() - t0), 1.5);
  clock.Advance(-1s);  // time never goes backwards
  EXPECT_DOUBLE_EQ(ToSeconds(clock.Now() - t0), 1.5);
}

TEST(FakeClockTest, SecondsConversionRoundTrips) {
  EXPECT_DOUBLE_EQ(ToSeconds(FromSeconds(0.25)), 0.25);
}

}  // namespace
}  // namespace nxtmap
