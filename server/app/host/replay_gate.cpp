#include "server/app/host/replay_gate.h"

#include <cassert>

namespace nxtmap::host {
namespace {

ReplayProgress ProgressAt(const app::ReplayStep& step, bool paused, bool holding, bool seeking) {
  return {step.index, step.total, step.robot_time_s, step.robot_end_s, paused, holding, seeking};
}

}  // namespace

void ReplayGate::Reset([[maybe_unused]] const HostLock& lock) {
  assert(lock.owns_lock());
  steps_allowed_ = 0;
  seek_to_.reset();
  restart_ = false;
  at_ = 0;
}

void ReplayGate::OnResume([[maybe_unused]] const HostLock& lock) {
  assert(lock.owns_lock());
  steps_allowed_ = 0;
}

bool ReplayGate::Step() {
  std::lock_guard lock(state_.mu);
  if (state_.phase != HostPhase::kReplaying) return false;
  state_.paused = true;
  ++steps_allowed_;
  state_.cv.notify_all();
  return true;
}

bool ReplayGate::Seek(int step) {
  std::lock_guard lock(state_.mu);
  if (state_.phase != HostPhase::kReplaying || step < 0) return false;
  if (step < at_) restart_ = true;  // kept if one is pending already
  seek_to_ = step;
  steps_allowed_ = 0;
  state_.cv.notify_all();
  return true;
}

void ReplayGate::SetSpeed(double speed) {
  std::lock_guard lock(state_.mu);
  speed_ = speed > 0.0 ? speed : kAsFastAsPossible;
  state_.cv.notify_all();
}

double ReplayGate::speed() const {
  std::lock_guard lock(state_.mu);
  return speed_;
}

void ReplayGate::BeforeStep(const app::ReplayStep& step, ReplayPacer& pacer, std::atomic<bool>& run_stop) {
  HostLock lock(state_.mu);
  at_ = step.index;
  // Reports without the lock; the state may have changed when it is taken again.
  const auto report = [&](bool holding, bool seeking) {
    const ReplayProgress progress = ProgressAt(step, state_.paused, holding, seeking);
    lock.unlock();
    sink_.OnReplayProgress(progress);
    lock.lock();
  };
  bool held = false;
  for (;;) {
    if (state_.end_requested.load() || restart_) {
      run_stop.store(true);
      break;
    }
    if (seek_to_) {
      if (step.index < *seek_to_) {
        state_.holding.store(false);
        report(false, true);
        return;  // no pacing, no hold on the way
      }
      seek_to_.reset();
      pacer.Restart();
    }
    if (state_.paused && steps_allowed_ > 0) {
      --steps_allowed_;
      pacer.Restart();
      break;
    }
    if (state_.paused) {
      if (!held) {
        held = true;
        state_.holding.store(true);
        report(true, false);
        continue;  // the state may have changed while reporting
      }
      state_.cv.wait(lock);  // Resume, Step, Seek, Stop or EmergencyStop wake it
      continue;
    }
    if (held) {
      held = false;
      state_.holding.store(false);
      pacer.Restart();  // resumed: a new stretch
    }
    const Duration wait = pacer.WaitBefore(step.robot_time_s, speed_);
    if (wait <= Duration::zero()) break;
    // A pause, a new speed, a seek or a stop wakes it early; the loop then looks again.
    state_.cv.wait_for(lock, wait);
  }
  state_.holding.store(false);
  const ReplayProgress progress = ProgressAt(step, state_.paused, false, false);
  lock.unlock();
  sink_.OnReplayProgress(progress);
}

std::optional<int> ReplayGate::TakeRestart() {
  std::lock_guard lock(state_.mu);
  std::optional<int> again;
  if (restart_ && !state_.end_requested.load()) again = seek_to_.value_or(0);
  restart_ = false;
  at_ = 0;
  return again;
}

}  // namespace nxtmap::host
