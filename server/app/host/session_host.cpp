#include "server/app/host/session_host.h"

#include <sys/resource.h>
#include <unistd.h>

#include <exception>
#include <utility>

#include "server/app/host/live_connection.h"
#include "server/app/host/replay_run.h"

namespace nxtmap::host {
namespace {

// How much lower than the front end's thread the host's thread runs (nice steps).
constexpr int kWorkerNice = 5;

}  // namespace

SessionHost::SessionHost(HostSink& sink) : sink_(sink), gate_(state_, sink) {}

SessionHost::~SessionHost() {
  EmergencyStop();
  if (thread_.joinable()) thread_.join();
}

bool SessionHost::BeginThread(HostPhase phase) {
  HostLock lock(state_.mu);
  if (state_.phase != HostPhase::kIdle) return false;
  // The previous thread has entered kIdle as its very last step: joining it is immediate.
  if (thread_.joinable()) thread_.join();
  state_.phase = phase;
  state_.start_requested = state_.disconnect_requested = state_.paused = state_.checking = false;
  state_.check_requested.reset();
  state_.end_requested.store(false);
  state_.emergency.store(false);
  gate_.Reset(lock);
  return true;
}

template <typename Body>
void SessionHost::StartThread(Body body) {
  thread_ = std::thread([this, body = std::move(body)]() mutable {
    // The front end's thread goes first when the two share a busy CPU (docs/gui.md 3.2
    // "Flooding": the window must never wait for the session). Linux keeps a nice value a
    // thread, inherited by the threads this one starts (the simulated robot's); raising it
    // needs no privilege, and a refusal only leaves the priority as it was.
    (void)::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), kWorkerNice);
    try {
      body();
    } catch (const std::exception& e) {
      sink_.OnLog(std::string("internal error, the session ended: ") + e.what(), true);
      sink_.OnLink({});
    }
    EnterPhase(state_, sink_, HostPhase::kIdle);
  });
}

bool SessionHost::Connect(app::RunOptions options) {
  if (!BeginThread(HostPhase::kConnecting)) return false;
  sink_.OnPhase(HostPhase::kConnecting);
  StartThread([this, options = std::move(options)]() mutable { RunLiveConnection(std::move(options), state_, sink_); });
  return true;
}

bool SessionHost::Continue(app::RunOptions options) {
  if (options.continue_log.empty() || !BeginThread(HostPhase::kConnecting)) return false;
  {
    std::lock_guard lock(state_.mu);
    state_.start_requested = true;  // the session starts as soon as the link is up
  }
  sink_.OnPhase(HostPhase::kConnecting);
  StartThread([this, options = std::move(options)]() mutable { RunLiveConnection(std::move(options), state_, sink_); });
  return true;
}

bool SessionHost::Replay(std::string log_path, std::string out_dir, std::optional<int> paused_at) {
  if (!BeginThread(HostPhase::kReplaying)) return false;
  if (paused_at) {
    // Before the thread starts: asked after it, the replay could already be past the step.
    {
      std::lock_guard lock(state_.mu);
      state_.paused = true;
    }
    gate_.Seek(*paused_at);
  }
  sink_.OnPhase(HostPhase::kReplaying);
  StartThread([this, log_path = std::move(log_path), out_dir = std::move(out_dir)] {
    RunReplay(log_path, out_dir, gate_, sink_);
  });
  return true;
}

bool SessionHost::Start() {
  std::lock_guard lock(state_.mu);
  if (state_.phase != HostPhase::kConnected) return false;
  state_.start_requested = true;
  state_.cv.notify_all();
  return true;
}

bool SessionHost::CheckRobot(RobotCheck check) {
  std::lock_guard lock(state_.mu);
  if (state_.phase != HostPhase::kConnected || state_.start_requested || state_.checking ||
      state_.check_requested) {
    return false;
  }
  state_.check_requested = check;
  state_.cv.notify_all();
  return true;
}

bool SessionHost::Pause() {
  HostPhase now;
  {
    std::lock_guard lock(state_.mu);
    const HostPhase p = state_.phase;
    const bool starting = p == HostPhase::kConnected && state_.start_requested;
    const bool replaying = p == HostPhase::kReplaying && !state_.paused;
    if (p != HostPhase::kRunning && !starting && !replaying) return false;
    state_.paused = true;
    if (p == HostPhase::kRunning || starting) state_.phase = HostPhase::kPaused;
    now = state_.phase;
    state_.cv.notify_all();  // a replay waiting out its pace holds at once
  }
  sink_.OnPhase(now);
  sink_.OnLog(now == HostPhase::kReplaying ? "replay paused before its next step"
                                           : "pause requested: the session pauses after the robot's current command",
              false);
  return true;
}

bool SessionHost::Resume() {
  HostPhase now;
  {
    HostLock lock(state_.mu);
    if (!state_.paused) return false;
    state_.paused = false;
    gate_.OnResume(lock);
    if (state_.phase == HostPhase::kPaused) state_.phase = HostPhase::kRunning;
    now = state_.phase;
    state_.cv.notify_all();
  }
  sink_.OnPhase(now);
  return true;
}

bool SessionHost::replay_paused() const {
  std::lock_guard lock(state_.mu);
  return state_.phase == HostPhase::kReplaying && state_.paused;
}

bool SessionHost::Stop() {
  {
    std::lock_guard lock(state_.mu);
    const HostPhase p = state_.phase;
    if (p != HostPhase::kRunning && p != HostPhase::kPaused && p != HostPhase::kReplaying) return false;
    state_.end_requested.store(true);
    state_.paused = false;
    if (p != HostPhase::kReplaying) state_.phase = HostPhase::kStopping;
    state_.cv.notify_all();
  }
  if (phase() == HostPhase::kStopping) sink_.OnPhase(HostPhase::kStopping);
  sink_.OnLog("stop requested: the session ends after the robot's current command", false);
  return true;
}

bool SessionHost::Disconnect() {
  std::lock_guard lock(state_.mu);
  if (state_.phase != HostPhase::kConnected && state_.phase != HostPhase::kConnecting) return false;
  state_.disconnect_requested = true;
  state_.cv.notify_all();
  return true;
}

void SessionHost::EmergencyStop() {
  bool stopping = false;
  {
    std::lock_guard lock(state_.mu);
    state_.emergency.store(true);
    state_.end_requested.store(true);
    state_.disconnect_requested = true;
    state_.paused = false;
    if (state_.phase == HostPhase::kRunning || state_.phase == HostPhase::kPaused) {
      state_.phase = HostPhase::kStopping;
    }
    stopping = state_.phase != HostPhase::kIdle;
    state_.cv.notify_all();
  }
  if (stopping) {
    sink_.OnPhase(phase());
    sink_.OnLog("EMERGENCY STOP: the robot's current command is cut short and the robot stopped", true);
  }
}

}  // namespace nxtmap::host
