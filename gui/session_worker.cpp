#include "gui/session_worker.h"

#include <chrono>

#include "gui/gui_session_core.h"
#include "server/app/live_robot.h"
#include "server/app/replay.h"
#include "server/app/session_log.h"
#include "server/app/session_outputs.h"

namespace nxtmap::gui {
namespace {


constexpr const char* kProgram = "nxtmap-server 0.1.0 (GUI)";
constexpr auto kIdlePoll = std::chrono::milliseconds(50);        // link upkeep while idle/paused

constexpr auto kLinkReportInterval = std::chrono::milliseconds(200);

// The replay's notes and warnings, into the log pane.
class ForwardInfo final : public app::RunObserver {
 public:
  explicit ForwardInfo(WorkerSink& sink) : sink_(sink) {}
  void OnInfo(const std::string& line) override { sink_.OnLog(line, false); }

 private:
  WorkerSink& sink_;
};

// Delegates to the real stream and, during the connection's waits, lets the link's state
// be reported now and then (through `report`, which outlives the stream; empty: no report).
class ReportingStream final : public ByteStream {
 public:
  ReportingStream(std::unique_ptr<ByteStream> inner, const std::function<void()>& report)
      : inner_(std::move(inner)), report_(report) {}

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    Result<std::size_t> r = inner_->ReadSome(out, timeout);
    const auto now = std::chrono::steady_clock::now();
    if (report_ && now - last_report_ >= kLinkReportInterval) {
      last_report_ = now;
      report_();
    }
    return r;
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    return inner_->WriteAll(bytes, timeout);
  }
  void Close() override { inner_->Close(); }
  bool IsOpen() const override { return inner_->IsOpen(); }
  std::string Describe() const override { return inner_->Describe(); }

 private:
  std::unique_ptr<ByteStream> inner_;
  const std::function<void()>& report_;
  std::chrono::steady_clock::time_point last_report_{};
};

}  // namespace

const char* ToString(WorkerPhase phase) {
  switch (phase) {
    case WorkerPhase::kIdle: return "disconnected";
    case WorkerPhase::kConnecting: return "connecting";
    case WorkerPhase::kConnected: return "connected";
    case WorkerPhase::kRunning: return "running";
    case WorkerPhase::kPaused: return "paused";
    case WorkerPhase::kStopping: return "stopping";
    case WorkerPhase::kReplaying: return "replaying";
  }
  return "?";
}

SessionWorker::SessionWorker(WorkerSink& sink) : sink_(sink) {}

SessionWorker::~SessionWorker() {
  EmergencyStop();
  if (thread_.joinable()) thread_.join();
}

WorkerPhase SessionWorker::phase() const {
  std::lock_guard lock(mu_);
  return phase_;
}

void SessionWorker::SetPhase(WorkerPhase phase) {
  {
    std::lock_guard lock(mu_);
    phase_ = phase;
  }
  sink_.OnPhase(phase);
}

bool SessionWorker::BeginThread(WorkerPhase phase) {
  std::unique_lock lock(mu_);
  if (phase_ != WorkerPhase::kIdle) return false;
  // The previous thread has set kIdle as its very last step: joining it is immediate.
  if (thread_.joinable()) thread_.join();
  phase_ = phase;
  start_requested_ = disconnect_requested_ = paused_ = false;
  replay_steps_allowed_ = 0;
  seek_to_.reset();
  restart_replay_ = false;
  replay_at_ = 0;
  end_requested_.store(false);
  emergency_.store(false);
  return true;
}

void SessionWorker::Guarded(const std::function<void()>& body) {
  // An exception must not escape the thread (std::terminate, gui.md 3.2): it ends the
  // connection or replay with its message, and the window is ready again.
  try {
    body();
  } catch (const std::exception& e) {
    sink_.OnLog(std::string("internal error, the session ended: ") + e.what(), true);
    sink_.OnLink({});
    SetPhase(WorkerPhase::kIdle);
  }
}

bool SessionWorker::Connect(app::RunOptions options) {
  if (!BeginThread(WorkerPhase::kConnecting)) return false;
  sink_.OnPhase(WorkerPhase::kConnecting);
  thread_ = std::thread([this, options = std::move(options)]() mutable {
    Guarded([&] { RunConnection(std::move(options)); });
  });
  return true;
}

bool SessionWorker::Replay(std::string log_path, std::string out_dir) {
  if (!BeginThread(WorkerPhase::kReplaying)) return false;
  sink_.OnPhase(WorkerPhase::kReplaying);
  thread_ = std::thread([this, log_path = std::move(log_path), out_dir = std::move(out_dir)] {
    Guarded([&] { RunReplay(log_path, out_dir); });
  });
  return true;
}

bool SessionWorker::Start() {
  std::lock_guard lock(mu_);
  if (phase_ != WorkerPhase::kConnected) return false;
  start_requested_ = true;
  cv_.notify_all();
  return true;
}

bool SessionWorker::Pause() {
  WorkerPhase now;
  {
    std::lock_guard lock(mu_);
    const bool starting = phase_ == WorkerPhase::kConnected && start_requested_;
    if (phase_ != WorkerPhase::kRunning && !starting && !(phase_ == WorkerPhase::kReplaying && !paused_)) {
      return false;
    }
    paused_ = true;
    if (phase_ == WorkerPhase::kRunning || starting) phase_ = WorkerPhase::kPaused;
    now = phase_;
  }
  sink_.OnPhase(now);
  sink_.OnLog(now == WorkerPhase::kReplaying ? "replay paused before its next step"
                                             : "pause requested: the session pauses after the robot's current command",
              false);
  return true;
}

bool SessionWorker::Resume() {
  WorkerPhase now;
  {
    std::lock_guard lock(mu_);
    if (!paused_) return false;
    paused_ = false;
    replay_steps_allowed_ = 0;
    if (phase_ == WorkerPhase::kPaused) phase_ = WorkerPhase::kRunning;
    now = phase_;
    cv_.notify_all();
  }
  sink_.OnPhase(now);
  return true;
}

bool SessionWorker::StepReplay() {
  std::lock_guard lock(mu_);
  if (phase_ != WorkerPhase::kReplaying) return false;
  paused_ = true;
  ++replay_steps_allowed_;
  cv_.notify_all();
  return true;
}

bool SessionWorker::SeekReplay(int step) {
  std::lock_guard lock(mu_);
  if (phase_ != WorkerPhase::kReplaying || step < 0) return false;
  if (step < replay_at_) restart_replay_ = true;  // kept if one is pending already
  seek_to_ = step;
  replay_steps_allowed_ = 0;
  cv_.notify_all();
  return true;
}

void SessionWorker::SetReplaySpeed(double speed) {
  std::lock_guard lock(mu_);
  replay_speed_ = speed > 0.0 ? speed : kAsFastAsPossible;
  cv_.notify_all();
}

double SessionWorker::replay_speed() const {
  std::lock_guard lock(mu_);
  return replay_speed_;
}

bool SessionWorker::replay_paused() const {
  std::lock_guard lock(mu_);
  return phase_ == WorkerPhase::kReplaying && paused_;
}

bool SessionWorker::Stop() {
  {
    std::lock_guard lock(mu_);
    if (phase_ != WorkerPhase::kRunning && phase_ != WorkerPhase::kPaused && phase_ != WorkerPhase::kReplaying) {
      return false;
    }
    end_requested_.store(true);
    paused_ = false;
    if (phase_ != WorkerPhase::kReplaying) phase_ = WorkerPhase::kStopping;
    cv_.notify_all();
  }
  if (phase() == WorkerPhase::kStopping) sink_.OnPhase(WorkerPhase::kStopping);
  sink_.OnLog("stop requested: the session ends after the robot's current command", false);
  return true;
}

bool SessionWorker::Disconnect() {
  std::lock_guard lock(mu_);
  if (phase_ != WorkerPhase::kConnected && phase_ != WorkerPhase::kConnecting) return false;
  disconnect_requested_ = true;
  cv_.notify_all();
  return true;
}

void SessionWorker::EmergencyStop() {
  bool stopping = false;
  {
    std::lock_guard lock(mu_);
    emergency_.store(true);
    end_requested_.store(true);
    disconnect_requested_ = true;
    paused_ = false;
    if (phase_ == WorkerPhase::kRunning || phase_ == WorkerPhase::kPaused) phase_ = WorkerPhase::kStopping;
    stopping = phase_ != WorkerPhase::kIdle;
    cv_.notify_all();
  }
  if (stopping) {
    sink_.OnPhase(phase());
    sink_.OnLog("EMERGENCY STOP: the robot's current command is cut short and the robot stopped", true);
  }
}

void SessionWorker::WaitWhilePaused(const std::function<void()>& keep_alive) {
  std::unique_lock lock(mu_);
  if (!paused_) return;
  lock.unlock();
  sink_.OnPhase(WorkerPhase::kPaused);
  lock.lock();
  holding_.store(true);
  while (paused_ && !end_requested_.load()) {
    cv_.wait_for(lock, kIdlePoll);
    if (keep_alive) {
      lock.unlock();
      keep_alive();
      lock.lock();
    }
  }
  holding_.store(false);
  const WorkerPhase now = phase_;
  lock.unlock();
  sink_.OnPhase(now);
}

bool SessionWorker::WaitForStart(const std::function<void()>& keep_alive) {
  std::unique_lock lock(mu_);
  while (!start_requested_ && !disconnect_requested_ && !end_requested_.load()) {
    cv_.wait_for(lock, kIdlePoll);
    lock.unlock();
    keep_alive();
    lock.lock();
  }
  return start_requested_ && !disconnect_requested_ && !end_requested_.load();
}

void SessionWorker::RunConnection(app::RunOptions options) {
  // The stream's reads report the link's state now and then, also during long commands.
  std::function<void()> report_link;
  app::LiveRobotHooks live_hooks;
  live_hooks.info = [&](const std::string& line) { sink_.OnLog(line, false); };
  live_hooks.wrap_stream = [&](std::unique_ptr<ByteStream> s) -> std::unique_ptr<ByteStream> {
    return std::make_unique<ReportingStream>(std::move(s), report_link);
  };
  Result<std::unique_ptr<app::LiveRobot>> opened =
      app::LiveRobot::Open(options, kProgram, &emergency_, live_hooks);
  if (!opened.ok()) {
    sink_.OnLog(opened.error().message, true);
    sink_.OnLink({});
    SetPhase(WorkerPhase::kIdle);
    return;
  }
  app::LiveRobot& link = **opened;
  app::RobotLink& robot = link.robot();
  const auto report = [&robot] { return LinkReport{true, robot.state(), robot.stats(), robot.endpoint()}; };
  report_link = [&] { sink_.OnLink(report()); };
  SetPhase(WorkerPhase::kConnected);
  report_link();
  const auto keep_alive = [&] {
    if (Status s = robot.Poll(); !s.ok()) sink_.OnLog("link: " + s.error().ToString(), true);
    report_link();
  };

  // Wait for Start; then the session, as app::RunSessionCore with the GUI's hooks.
  if (!WaitForStart(keep_alive)) {
    if (emergency_.load()) {
      if (Result<Pose2> stopped = robot.Stop(); !stopped.ok()) {
        sink_.OnLog("could not stop the robot: " + stopped.error().ToString(), true);
      }
    }
    link.log().WriteEnd("stopped", "disconnected before a session started");
    sink_.OnLog("disconnected", false);
    report_link = nullptr;
    sink_.OnLink({});
    SetPhase(WorkerPhase::kIdle);
    return;
  }
  {
    std::lock_guard lock(mu_);
    if (phase_ != WorkerPhase::kPaused) phase_ = WorkerPhase::kRunning;
  }
  sink_.OnPhase(phase());
  sink_.OnLog("session started", false);
  app::CoreInputs in = link.SessionInputs(&end_requested_);
  GuiCoreHooks hooks;
  hooks.publish = [&](std::shared_ptr<const ViewSnapshot> v) { sink_.OnSnapshot(std::move(v)); };
  hooks.log = [&](const std::string& line, bool error) { sink_.OnLog(line, error); };
  hooks.before_step = [&] {
    WaitWhilePaused(keep_alive);
    report_link();
  };
  app::RunSummary summary = RunGuiSessionCore(in, hooks, link.world());

  // Stop the robot (however the session ended) unless the link is gone; metrics.
  link.Finish(summary, [&](const std::string& line) { sink_.OnLog(line, true); });
  LinkReport last = report();
  report_link = nullptr;
  sink_.OnLog(std::string("session ") + ToString(summary.end) + ": " + summary.message + "; outputs in " +
                  link.paths().dir,
              summary.end == app::RunEnd::kFailed || summary.end == app::RunEnd::kLinkLost);
  sink_.OnSummary(summary);
  last.open = false;
  sink_.OnLink(last);
  SetPhase(WorkerPhase::kIdle);
}

void SessionWorker::BeforeReplayStep(const app::ReplayStep& step, ReplayPacer& pacer,
                                     std::atomic<bool>& run_stop) {
  std::unique_lock lock(mu_);
  replay_at_ = step.index;
  const auto report = [&](bool holding, bool seeking) {
    const ReplayProgress progress{step.index, step.total, step.robot_time_s, step.robot_end_s,
                                  paused_, holding, seeking};
    lock.unlock();
    sink_.OnReplayProgress(progress);
    lock.lock();
  };
  bool held = false;
  for (;;) {
    if (end_requested_.load() || restart_replay_) {
      run_stop.store(true);
      break;
    }
    if (seek_to_) {
      if (step.index < *seek_to_) {
        holding_.store(false);
        report(false, true);
        return;  // no pacing, no hold on the way
      }
      seek_to_.reset();
      pacer.Restart();
    }
    if (paused_ && replay_steps_allowed_ > 0) {
      --replay_steps_allowed_;
      pacer.Restart();
      break;
    }
    if (paused_) {
      if (!held) {
        held = true;
        holding_.store(true);
        report(true, false);
        continue;  // the state may have changed while reporting
      }
      cv_.wait(lock);  // Resume, StepReplay, SeekReplay, Stop or EmergencyStop wake it
      continue;
    }
    if (held) {
      held = false;
      holding_.store(false);
      pacer.Restart();  // resumed: a new stretch
    }
    const Duration wait = pacer.WaitBefore(step.robot_time_s, replay_speed_);
    if (wait <= Duration::zero()) break;
    // A pause, a new speed, a seek or a stop wakes it early; the loop then looks again.
    cv_.wait_for(lock, wait);
  }
  holding_.store(false);
  const bool paused = paused_;
  lock.unlock();
  sink_.OnReplayProgress({step.index, step.total, step.robot_time_s, step.robot_end_s, paused, false, false});
}

void SessionWorker::RunReplay(const std::string& log_path, const std::string& out_dir) {
  // app::ReplaySessionLog (server/app/replay.cpp) itself, with the GUI's hooks; a seek back
  // ends the run and replays again from the start (the replay is deterministic).
  ForwardInfo info(sink_);
  GuiCoreHooks hooks;
  hooks.publish = [&](std::shared_ptr<const ViewSnapshot> v) { sink_.OnSnapshot(std::move(v)); };
  hooks.log = [&](const std::string& line, bool error) { sink_.OnLog(line, error); };
  SteadyClock clock;
  ReplayPacer pacer(clock);
  std::atomic<bool> run_stop{false};
  app::ReplayOptions options;
  options.observer = &info;
  options.stop = &run_stop;
  options.program = "nxtmap-server 0.1.0 (GUI replay)";
  options.prepare = [&](app::CoreInputs& in, const std::shared_ptr<const sim::World>& world) {
    sink_.OnLog("replaying " + log_path + " into " + out_dir, false);
    AttachGuiHooks(in, hooks, world);
  };
  options.before_step = [&](const app::ReplayStep& step) { BeforeReplayStep(step, pacer, run_stop); };
  for (;;) {
    Result<app::RunSummary> summary = app::ReplaySessionLog(log_path, out_dir, options);
    std::optional<int> again;
    {
      std::lock_guard lock(mu_);
      if (restart_replay_ && !end_requested_.load()) again = seek_to_.value_or(0);
      restart_replay_ = false;
      replay_at_ = 0;
    }
    if (summary.ok() && again) {
      sink_.OnLog("seeking back to step " + std::to_string(*again) + ": the replay starts again from the log's start",
                  false);
      run_stop.store(false);
      pacer.Restart();
      continue;
    }
    if (!summary.ok()) {
      sink_.OnLog(summary.error().ToString(), true);
      SetPhase(WorkerPhase::kIdle);
      return;
    }
    sink_.OnLog(std::string("replay ") + ToString(summary->end) + ": " + summary->message + "; outputs in " + out_dir,
                false);
    sink_.OnSummary(*summary);
    SetPhase(WorkerPhase::kIdle);
    return;
  }
}

}  // namespace nxtmap::gui
