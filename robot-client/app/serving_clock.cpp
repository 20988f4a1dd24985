#include "robot-client/app/serving_clock.h"

#include <algorithm>

namespace nxtmap::robot {

void ServingClock::SleepFor(Duration d) {
  if (!hook_) {
    inner_.SleepFor(d);
    return;
  }
  const TimePoint deadline = inner_.Now() + d;
  for (;;) {
    hook_();
    const Duration left = deadline - inner_.Now();
    if (left <= Duration::zero()) return;
    inner_.SleepFor(std::min(left, kSlice));
  }
}

}  // namespace nxtmap::robot
