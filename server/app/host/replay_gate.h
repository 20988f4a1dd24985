#pragma once
// A replay's controls and the gate before each of its steps (docs/gui.md 4.6 item 10). Its
// steps are the session's steps, one robot request each (a move, a pose query or a whole
// sweep). The gate holds a step while the replay is paused, lets StepReplay's single steps
// through, runs to a seek target as fast as possible (a seek back ends the run, to be
// replayed from the log's start, since the replay is deterministic) and paces the rest by
// the robot's clock of the log (replay_pacer.h), never the front end's thread. Its controls
// are kept under the host's lock (host_state.h), beside the pause they work with.

#include <atomic>
#include <optional>

#include "server/app/host/host_sink.h"
#include "server/app/host/host_state.h"
#include "server/app/host/replay_pacer.h"
#include "server/app/run/replay.h"

namespace nxtmap::host {

class ReplayGate {
 public:
  // Both must outlive the gate.
  ReplayGate(HostState& state, HostSink& sink) : state_(state), sink_(sink) {}
  ReplayGate(const ReplayGate&) = delete;
  ReplayGate& operator=(const ReplayGate&) = delete;

  // With the host's lock held: a new replay (or connection) begins; a Resume ends the
  // single steps still allowed.
  void Reset(const HostLock& lock);
  void OnResume(const HostLock& lock);

  // The front end's controls; Step and Seek return false, doing nothing, unless a replay
  // runs. Step pauses the replay and lets exactly one more step run. Seek runs as fast as
  // possible to just before step `step` (app::ReplayStep::index), from the log's start when
  // that is behind, and keeps the pause as it was.
  bool Step();
  bool Seek(int step);
  // Any phase, for this and later replays: a multiple of the live session's pace (on the
  // robot's clock as the log records it), or kAsFastAsPossible (the default).
  void SetSpeed(double speed);
  double speed() const;

  // The hook before each step (app::ReplayOptions::before_step): seeks, holds while paused,
  // paces, reporting ReplayProgress; sets `run_stop` when the run must end (Stop, or a seek
  // back that replays from the start).
  void BeforeStep(const app::ReplayStep& step, ReplayPacer& pacer, std::atomic<bool>& run_stop);
  // After a run of the log: the step to seek to when a seek back asked for the log to be
  // replayed again from its start (and no stop came), else nothing; clears the request.
  std::optional<int> TakeRestart();

 private:
  HostState& state_;
  HostSink& sink_;
  double speed_ = kAsFastAsPossible;
  int steps_allowed_ = 0;       // Step: steps that may run although paused
  std::optional<int> seek_to_;  // Seek's target step
  bool restart_ = false;        // a seek back: replay again from the start
  int at_ = 0;                  // the step about to run
};

}  // namespace nxtmap::host
