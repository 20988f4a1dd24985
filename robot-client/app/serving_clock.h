#pragma once
// A Clock decorator for hardware on a slow link, the partner of ServingStream: the
// hardware's own waits (the NXT drive waits up to about a poll to send a brake on time, the
// sonar between its telegrams) are cut into slices with the hook run between them, so the
// command loop serves the server's link through them too. The wait still ends at its
// deadline, the hook's time included. The hook must not sleep on this clock.

#include <functional>
#include <utility>

#include "common/clock.h"

namespace nxtmap::robot {

class ServingClock final : public Clock {
 public:
  static constexpr Duration kSlice = std::chrono::milliseconds(10);

  // `inner` must outlive the clock.
  explicit ServingClock(Clock& inner) : inner_(inner) {}

  // Runs between the slices of every wait; empty: none.
  void SetHook(std::function<void()> hook) { hook_ = std::move(hook); }

  TimePoint Now() const override { return inner_.Now(); }
  void SleepFor(Duration d) override;

 private:
  Clock& inner_;
  std::function<void()> hook_;
};

}  // namespace nxtmap::robot
