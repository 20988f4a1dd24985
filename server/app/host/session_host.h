#pragma once
// The Qt-free session host an interactive front end drives (docs/gui.md 3.1): the front end
// asks (Connect, Continue, Start, Pause, Resume, Stop, EmergencyStop, Disconnect, Replay and
// the replay's controls) and never waits; the host runs the link, the session or the replay
// on its own thread and reports through a HostSink (host_sink.h). One link or replay at a time:
// the live connection is live_connection.h, the replay replay_run.h with its controls in a
// ReplayGate (replay_gate.h); this class is the phase machine between them (host_phase.h).

#include <optional>
#include <string>
#include <thread>

#include "server/app/host/host_phase.h"
#include "server/app/host/host_sink.h"
#include "server/app/host/host_state.h"
#include "server/app/host/replay_gate.h"
#include "server/app/run/session_runner.h"

namespace nxtmap::host {

class SessionHost {
 public:
  // `sink` must outlive the host.
  explicit SessionHost(HostSink& sink);
  // Stops at once (as EmergencyStop) and joins the thread.
  ~SessionHost();
  SessionHost(const SessionHost&) = delete;
  SessionHost& operator=(const SessionHost&) = delete;

  // Each returns false, doing nothing, when the host is in no phase to do it.
  bool Connect(app::RunOptions options);  // kIdle
  // kIdle, options.continue_log set: connects as Connect does and starts the continued
  // session at once (server/app/run/continuation.h): it replays the earlier session's log
  // to its end, reported as a running session, then the robot goes on from there.
  bool Continue(app::RunOptions options);
  bool Start();                           // kConnected
  // kRunning (or kConnected once Start was asked), or kReplaying not paused: the session
  // pauses after the robot's current command, the replay before its next step.
  bool Pause();
  bool Resume();      // kPaused, or kReplaying paused
  bool Stop();        // kRunning/kPaused/kReplaying: ends after the robot's current command
  bool Disconnect();  // kConnected (or kConnecting: gives up after the handshake's timeout)
  // kIdle. With `paused_at`, the replay starts paused and seeking that step.
  bool Replay(std::string log_path, std::string out_dir, std::optional<int> paused_at = std::nullopt);
  // kConnected before Start, no check running: runs `check` on the robot (robot_check.h),
  // reported through HostSink::OnCheck and a log line.
  bool CheckRobot(RobotCheck check);
  // The replay's controls (ReplayGate::Step, Seek, SetSpeed).
  bool StepReplay() { return gate_.Step(); }
  bool SeekReplay(int step) { return gate_.Seek(step); }
  void SetReplaySpeed(double speed) { gate_.SetSpeed(speed); }
  double replay_speed() const { return gate_.speed(); }
  bool replay_paused() const;

  // Always possible, never waits: cuts the robot's current command short, sends it STOP,
  // saves everything and closes the link.
  void EmergencyStop();

  HostPhase phase() const { return CurrentPhase(state_); }
  // True while the session or the replay is held by a pause, between two robot requests.
  bool holding() const { return state_.holding.load(); }

 private:
  // Leaves kIdle for `phase`, with every request cleared; false in any other phase.
  bool BeginThread(HostPhase phase);
  // Runs `body` on the host's thread, then enters kIdle. An exception must not escape the
  // thread (std::terminate, docs/gui.md 3.2): it ends the run with its message.
  template <typename Body>
  void StartThread(Body body);

  HostSink& sink_;
  HostState state_;
  ReplayGate gate_;
  std::thread thread_;
};

}  // namespace nxtmap::host
