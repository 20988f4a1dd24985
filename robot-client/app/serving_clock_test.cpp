#include "robot-client/app/serving_clock.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/fake_clock.h"

namespace nxtmap::robot {
namespace {

using namespace std::chrono_literals;

TEST(ServingClockTest, AWaitIsSlicedWithTheHookBetweenSlicesAndEndsAtItsDeadline) {
  FakeClock inner;
  ServingClock clock(inner);
  std::vector<TimePoint> hooked;
  clock.SetHook([&] { hooked.push_back(inner.Now()); });
  const TimePoint start = clock.Now();
  clock.SleepFor(95ms);
  EXPECT_EQ(clock.Now() - start, 95ms);
  // Before the first slice and after each of the ten (the last one 5 ms).
  ASSERT_EQ(hooked.size(), 11u);
  for (std::size_t i = 1; i < hooked.size(); ++i) {
    EXPECT_LE(hooked[i] - hooked[i - 1], ServingClock::kSlice);
  }
}

TEST(ServingClockTest, TheHooksOwnTimeCountsTowardTheWait) {
  FakeClock inner;
  ServingClock clock(inner);
  int hooks = 0;
  // A hook that takes 30 ms (serving the link): a 100 ms wait still ends at 100 ms.
  clock.SetHook([&] {
    ++hooks;
    inner.Advance(30ms);
  });
  const TimePoint start = clock.Now();
  clock.SleepFor(100ms);
  EXPECT_GE(clock.Now() - start, 100ms);
  EXPECT_LT(clock.Now() - start, 100ms + 30ms);
  EXPECT_LE(hooks, 5);
}

TEST(ServingClockTest, WithoutAHookItIsTheInnerClock) {
  FakeClock inner;
  ServingClock clock(inner);
  const TimePoint start = inner.Now();
  clock.SleepFor(250ms);
  EXPECT_EQ(inner.Now() - start, 250ms);
  EXPECT_EQ(clock.Now(), inner.Now());
  clock.SetHook([] {});
  clock.SetHook(nullptr);
  const TimePoint before = inner.Now();
  clock.SleepFor(20ms);
  EXPECT_EQ(inner.Now() - before, 20ms);
}

}  // namespace
}  // namespace nxtmap::robot
