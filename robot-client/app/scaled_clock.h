#pragma once
// Robot time that runs `factor` times as fast as real time: the simulated robot's
// --speed, between "real time" (1) and "as fast as possible" (a FakeClock advanced by the
// loop's sleeps). Sleeps last 1/factor of what they ask for in real time.

#include <chrono>
#include <thread>

#include "common/check.h"
#include "common/clock.h"

namespace nxtmap::robot {

class ScaledClock final : public Clock {
 public:
  explicit ScaledClock(double factor) : factor_(factor), epoch_(real_.Now()) {
    NXTMAP_CHECK(factor > 0.0, "ScaledClock needs a positive factor");
  }
  TimePoint Now() const override {
    return epoch_ + std::chrono::duration_cast<Duration>((real_.Now() - epoch_) * factor_);
  }
  void SleepFor(Duration d) override {
    real_.SleepFor(std::chrono::duration_cast<Duration>(d / factor_));
  }

 private:
  SteadyClock real_;
  double factor_;
  TimePoint epoch_;
};

}  // namespace nxtmap::robot
