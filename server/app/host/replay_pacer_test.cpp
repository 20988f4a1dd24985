#include "server/app/host/replay_pacer.h"

#include <gtest/gtest.h>

#include "common/fake_clock.h"

namespace nxtmap::host {
namespace {

// Waits before steps logged at `times_s` at `speed`, the clock advanced by each wait and by
// `work_s` of the replay's own work per step.
std::vector<double> Waits(const std::vector<double>& times_s, double speed, double work_s = 0.0) {
  FakeClock clock;
  ReplayPacer pacer(clock);
  std::vector<double> waits;
  for (double t : times_s) {
    const Duration wait = pacer.WaitBefore(t, speed);
    waits.push_back(ToSeconds(wait));
    clock.Advance(wait);
    clock.Advance(FromSeconds(work_s));
  }
  return waits;
}

void ExpectNear(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-6) << "step " << i;
}

const std::vector<double> kLogTimes = {10.0, 11.0, 13.0, 13.5};

TEST(ReplayPacerTest, AtLivePaceEachStepWaitsForTheLoggedGap) {
  ExpectNear(Waits(kLogTimes, 1.0), {0.0, 1.0, 2.0, 0.5});
}

TEST(ReplayPacerTest, SpeedScalesTheWaits) {
  ExpectNear(Waits(kLogTimes, 4.0), {0.0, 0.25, 0.5, 0.125});
  ExpectNear(Waits(kLogTimes, 0.25), {0.0, 4.0, 8.0, 2.0});
}

TEST(ReplayPacerTest, AsFastAsPossibleNeverWaits) {
  ExpectNear(Waits(kLogTimes, kAsFastAsPossible), {0.0, 0.0, 0.0, 0.0});
}

TEST(ReplayPacerTest, TheReplaysOwnWorkCountsTowardsTheWait) {
  // 0.3 s of work after each step: the next wait is that much shorter, never negative.
  ExpectNear(Waits(kLogTimes, 1.0, 0.3), {0.0, 0.7, 1.7, 0.2});
  ExpectNear(Waits(kLogTimes, 1.0, 0.8), {0.0, 0.2, 1.2, 0.0});
}

TEST(ReplayPacerTest, APauseOrANewSpeedStartsANewStretch) {
  FakeClock clock;
  ReplayPacer pacer(clock);
  EXPECT_EQ(pacer.WaitBefore(0.0, 1.0), Duration::zero());
  clock.Advance(FromSeconds(1.0));
  EXPECT_EQ(pacer.WaitBefore(1.0, 1.0), Duration::zero());  // on time
  clock.Advance(FromSeconds(60.0));                         // held by a pause
  pacer.Restart();
  EXPECT_EQ(pacer.WaitBefore(2.0, 1.0), Duration::zero());  // no catching up, no waiting
  EXPECT_NEAR(ToSeconds(pacer.WaitBefore(3.0, 1.0)), 1.0, 1e-9);
  EXPECT_EQ(pacer.WaitBefore(3.0, 2.0), Duration::zero());  // a new speed: a new stretch
  EXPECT_NEAR(ToSeconds(pacer.WaitBefore(5.0, 2.0)), 1.0, 1e-9);
  EXPECT_EQ(pacer.WaitBefore(1.0, 2.0), Duration::zero());  // back at the log's start
}

}  // namespace
}  // namespace nxtmap::host
