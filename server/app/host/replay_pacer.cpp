#include "server/app/host/replay_pacer.h"

namespace nxtmap::host {

Duration ReplayPacer::WaitBefore(double session_time_s, double speed) {
  const TimePoint now = clock_.Now();
  if (speed <= 0.0) {
    anchored_ = false;
    return Duration::zero();
  }
  // A new stretch, or a step earlier in the log than the anchor (a replay from the start).
  if (!anchored_ || speed != speed_ || session_time_s < anchor_log_s_) {
    anchored_ = true;
    anchor_wall_ = now;
    anchor_log_s_ = session_time_s;
    speed_ = speed;
    return Duration::zero();
  }
  const TimePoint due = anchor_wall_ + FromSeconds((session_time_s - anchor_log_s_) / speed);
  return due > now ? due - now : Duration::zero();
}

}  // namespace nxtmap::host
