#pragma once
// The session and the link on a worker thread (issue 6, item 6; gui.md 3.1): the GUI asks
// (Connect, Start, Pause, Resume, Stop, EmergencyStop, Disconnect, Replay) and never
// waits; the worker reports through a WorkerSink, on its own thread. One connection at a
// time: Connect opens the robot (sim:WORLD in process, or a transport endpoint), the
// output folder and its session.log, and handshakes, as the headless server does
// (server/app/session_runner.cpp); the link is then kept alive until Start runs a session
// on it or Disconnect closes it. A session's end closes the link too (a new session starts
// from a new connection, as the robot must start at its start pose). A replay runs
// app::ReplaySessionLog on the thread; its hook before each step seeks, holds while paused
// and paces by the robot's clock of the log (replay_pacer.h), never the GUI thread.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gui/replay_pacer.h"
#include "gui/view_snapshot.h"
#include "protocol/connection.h"
#include "server/app/replay.h"
#include "server/app/session_runner.h"

namespace nxtmap::gui {

enum class WorkerPhase {
  kIdle,        // no link
  kConnecting,  // opening the link and handshaking
  kConnected,   // link up, no session yet
  kRunning,     // a session is running
  kPaused,      // a session is paused between two robot requests
  kStopping,    // a stop was requested; the robot's command ends, then everything is saved
  kReplaying,   // a session log is being replayed
};
const char* ToString(WorkerPhase phase);

struct LinkReport {
  bool open = false;  // false: no link (before Connect, after the end)
  protocol::LinkState state = protocol::LinkState::kConnecting;
  protocol::LinkStats stats;
  std::string endpoint;
};

// Where a replay is, reported before each of its steps and when a hold begins.
struct ReplayProgress {
  int step = 0;   // the log's commands replayed so far (app::ReplayStep::index)
  int steps = 0;  // the log's commands
  // The robot's clock at the next step and at the log's end (app::ReplayStep), by which
  // the replay is paced.
  double robot_time_s = 0.0;
  double robot_end_s = 0.0;
  bool paused = false;      // paused by the user (Pause, or StepReplay)
  bool holding = false;     // waiting before the next step for Resume, StepReplay or a seek
  bool seeking = false;     // running to a seek target as fast as possible
};

// Called on the worker thread; implementations must not block for long.
class WorkerSink {
 public:
  virtual ~WorkerSink() = default;
  virtual void OnPhase(WorkerPhase phase) = 0;
  virtual void OnLink(const LinkReport& report) = 0;
  virtual void OnLog(const std::string& line, bool error) = 0;
  virtual void OnSnapshot(std::shared_ptr<const ViewSnapshot> snapshot) = 0;
  // A session or a replay ended (its outputs are written).
  virtual void OnSummary(const app::RunSummary& summary) = 0;
  virtual void OnReplayProgress(const ReplayProgress& progress) { (void)progress; }
};

class SessionWorker {
 public:
  explicit SessionWorker(WorkerSink& sink);
  // Stops at once (as EmergencyStop) and joins the thread.
  ~SessionWorker();
  SessionWorker(const SessionWorker&) = delete;
  SessionWorker& operator=(const SessionWorker&) = delete;

  // Each returns false, doing nothing, when the worker is in no phase to do it.
  bool Connect(app::RunOptions options);  // kIdle
  bool Start();                           // kConnected
  bool Pause();                           // kRunning, or kReplaying not paused
  bool Resume();                          // kPaused, or kReplaying paused
  bool Stop();        // kRunning/kPaused: ends the session after the robot's current command
  bool Disconnect();  // kConnected (or kConnecting: gives up after the handshake's timeout)
  bool Replay(std::string log_path, std::string out_dir);  // kIdle
  // A replay's controls (kReplaying). Its steps are the session's steps, one robot request
  // each (a move, a pose query or a whole sweep). StepReplay pauses the replay and lets
  // exactly one more step run. SeekReplay runs as fast as possible to just before step
  // `step` (app::ReplayStep::index), from the start of the log when that is behind (the
  // replay is deterministic), and keeps the pause as it was.
  bool StepReplay();
  bool SeekReplay(int step);
  // Any phase, for this and later replays: a multiple of the live session's pace (on the
  // robot's clock as the log records it), or kAsFastAsPossible (replay_pacer.h; the default).
  void SetReplaySpeed(double speed);
  double replay_speed() const;
  bool replay_paused() const;

  // Always possible, never waits: cuts the robot's current command short, sends it STOP,
  // saves everything and closes the link.
  void EmergencyStop();

  WorkerPhase phase() const;
  // True while the session or the replay is held by a pause, between two robot requests.
  bool holding() const { return holding_.load(); }

 private:
  void SetPhase(WorkerPhase phase);
  bool BeginThread(WorkerPhase phase);
  void Guarded(const std::function<void()>& body);
  void RunConnection(app::RunOptions options);
  void RunReplay(const std::string& log_path, const std::string& out_dir);
  // The replay's hook before each step: seeks, holds while paused, paces; sets `run_stop`
  // when the replay must end (Stop, or a seek back that replays from the start).
  void BeforeReplayStep(const app::ReplayStep& step, ReplayPacer& pacer, std::atomic<bool>& run_stop);
  // Blocks while paused (calling `keep_alive` now and then); returns at once when running.
  void WaitWhilePaused(const std::function<void()>& keep_alive);
  // Waits in the connected phase until Start, Disconnect or a stop.
  bool WaitForStart(const std::function<void()>& keep_alive);

  WorkerSink& sink_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  WorkerPhase phase_ = WorkerPhase::kIdle;
  bool start_requested_ = false;
  bool disconnect_requested_ = false;
  bool paused_ = false;
  // The replay's controls.
  double replay_speed_ = kAsFastAsPossible;
  int replay_steps_allowed_ = 0;    // StepReplay: steps that may run although paused
  std::optional<int> seek_to_;      // SeekReplay's target step
  bool restart_replay_ = false;     // a seek back: replay again from the start
  int replay_at_ = 0;               // the step about to run
  std::atomic<bool> end_requested_{false};   // Stop or EmergencyStop: no further request
  std::atomic<bool> emergency_{false};       // EmergencyStop: also cut the current one short
  std::atomic<bool> holding_{false};
  std::thread thread_;
};

}  // namespace nxtmap::gui
