#pragma once
// The state a front end's requests change and the host's thread waits on: the phase, the
// pause, and the requests to start, disconnect and stop. SessionHost (session_host.h) owns
// and changes it; the live connection's waits (live_connection.h) and the replay's gate
// (replay_gate.h) read it. Every field is read and written under `mu`, and every change
// that a wait may be for wakes `cv`; the atomics are also read without the lock, by the
// session's stop checks and by the link, which an emergency stop cuts short.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "server/app/host/host_phase.h"
#include "server/app/host/host_sink.h"
#include "server/app/host/robot_check.h"

namespace nxtmap::host {

// The lock on HostState::mu; a `const HostLock&` parameter says the caller holds it.
using HostLock = std::unique_lock<std::mutex>;

struct HostState {
  mutable std::mutex mu;
  std::condition_variable cv;
  HostPhase phase = HostPhase::kIdle;
  bool start_requested = false;
  bool disconnect_requested = false;
  bool paused = false;                     // Pause (or StepReplay) until Resume or a stop
  std::optional<RobotCheck> check_requested;  // CheckRobot, taken by the connection's wait
  bool checking = false;                   // a check is running
  std::atomic<bool> end_requested{false};  // Stop or EmergencyStop: no further request
  std::atomic<bool> emergency{false};      // EmergencyStop: also cut the current one short
  std::atomic<bool> holding{false};        // held by a pause between two robot requests
};

HostPhase CurrentPhase(const HostState& state);
// Sets the phase under the lock, then reports it to `sink` without the lock.
void EnterPhase(HostState& state, HostSink& sink, HostPhase phase);

}  // namespace nxtmap::host
