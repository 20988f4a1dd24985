#pragma once
// Time is injected (docs/style.md rule 11): code that waits or timestamps takes a Clock&.
// SteadyClock is the real one; FakeClock (fake_clock.h) is advanced by hand or by
// SleepFor, so tests and the simulator never really sleep.

#include <chrono>

namespace nxtmap {

using Duration = std::chrono::nanoseconds;
using TimePoint = std::chrono::time_point<std::chrono::steady_clock, Duration>;

class Clock {
 public:
  virtual ~Clock() = default;
  virtual TimePoint Now() const = 0;
  // Blocks (real clock) or advances time (fake clock) by `d`.
  virtual void SleepFor(Duration d) = 0;
};

class SteadyClock final : public Clock {
 public:
  TimePoint Now() const override;
  void SleepFor(Duration d) override;
};

inline double ToSeconds(Duration d) { return std::chrono::duration<double>(d).count(); }

inline Duration FromSeconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

}  // namespace nxtmap
