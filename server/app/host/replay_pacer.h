#pragma once
// Pacing a replay by the session's own clock (docs/gui.md 4.6 item 10; the robot's time of
// each step, app::ReplayStep::robot_time_s): before each step, how long to wait so that the
// step starts when it started in the live session, scaled by the speed, counting the
// replay's own work since the stretch began. A stretch begins at the first step, after a
// pause, a single step, a seek or a change of speed, so that none of those make the replay
// rush to catch up.

#include "common/clock.h"

namespace nxtmap::host {

// Replay speeds: multiples of the live session's pace; kAsFastAsPossible never waits.
inline constexpr double kAsFastAsPossible = 0.0;

class ReplayPacer {
 public:
  explicit ReplayPacer(const Clock& clock) : clock_(clock) {}

  // The wait before the step the live session made at `session_time_s`, at `speed` (> 0,
  // or kAsFastAsPossible); zero when that moment has passed already.
  Duration WaitBefore(double session_time_s, double speed);
  // The next step begins a new stretch (no wait before it).
  void Restart() { anchored_ = false; }

 private:
  const Clock& clock_;
  bool anchored_ = false;
  TimePoint anchor_wall_{};
  double anchor_log_s_ = 0.0;
  double speed_ = 0.0;
};

}  // namespace nxtmap::host
