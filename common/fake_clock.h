#pragma once
// A clock that only moves when told to. SleepFor advances it at once, so a loop that
// "waits" 1.5 s for a watchdog runs in microseconds and deterministically.

#include "common/clock.h"

namespace nxtmap {

class FakeClock final : public Clock {
 public:
  explicit FakeClock(TimePoint start = TimePoint{}) : now_(start) {}
  TimePoint Now() const override { return now_; }
  void SleepFor(Duration d) override { Advance(d); }
  void Advance(Duration d) {
    if (d > Duration::zero()) now_ += d;
  }

 private:
  TimePoint now_;
};

}  // namespace nxtmap
