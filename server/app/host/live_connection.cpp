#include "server/app/host/live_connection.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>
#include <functional>
#include <string>

#include "server/app/host/reporting_stream.h"
#include "server/app/host/stop_at_once.h"
#include "server/app/host/view_session_core.h"
#include "server/app/run/live_robot.h"

namespace nxtmap::host {
namespace {

// Named in the session log's header and in metrics.json.
constexpr const char* kProgram = "nxtmap-server 0.1.0 (GUI)";
// How often the link is kept alive (and reported) while waiting for Start or a Resume.
constexpr auto kIdlePoll = std::chrono::milliseconds(50);

// A robot check asked for while connected, run off the session log (robot_check.h); its
// line is logged, its result returned for HostSink::OnCheck.
CheckResult RunCheck(app::RobotLink& robot, RobotCheck check, HostSink& sink) {
  robot.SetLogging(false);
  Result<CheckResult> r = RunRobotCheck(robot, check);
  robot.SetLogging(true);
  if (!r.ok()) {
    sink.OnLog(r.error().ToString(), true);
    return CheckResult{check, r.error().ToString(), std::nullopt, std::nullopt};
  }
  sink.OnLog("check " + r->text, false);
  return *r;
}

// Waits in kConnected until Start (true), Disconnect or a stop (false), calling
// `keep_alive` now and then and running the robot checks asked for. A check's result is
// reported once the host takes the next one (SessionHost::CheckRobot).
bool WaitForStart(HostState& state, HostSink& sink, const std::function<void()>& keep_alive,
                  const std::function<CheckResult(RobotCheck)>& check) {
  HostLock lock(state.mu);
  const auto asked = [&] { return state.start_requested || state.disconnect_requested || state.end_requested.load(); };
  while (!asked()) {
    state.cv.wait_for(lock, kIdlePoll);
    const std::optional<RobotCheck> wanted = std::exchange(state.check_requested, std::nullopt);
    state.checking = wanted.has_value();
    lock.unlock();
    std::optional<CheckResult> result;
    if (wanted) result = check(*wanted);
    keep_alive();
    lock.lock();
    state.checking = false;
    if (result) {
      lock.unlock();
      sink.OnCheck(*result);
      lock.lock();
    }
  }
  return state.start_requested && !state.disconnect_requested && !state.end_requested.load();
}

// Blocks while paused, calling `keep_alive` now and then; returns at once when running.
void WaitWhilePaused(HostState& state, HostSink& sink, const std::function<void()>& keep_alive) {
  HostLock lock(state.mu);
  if (!state.paused) return;
  lock.unlock();
  sink.OnPhase(HostPhase::kPaused);
  lock.lock();
  state.holding.store(true);
  while (state.paused && !state.end_requested.load()) {
    state.cv.wait_for(lock, kIdlePoll);
    lock.unlock();
    keep_alive();
    lock.lock();
  }
  state.holding.store(false);
  const HostPhase now = state.phase;
  lock.unlock();
  sink.OnPhase(now);
}

// kRunning, unless a Pause came with the Start (then it stays kPaused); reported.
void EnterSession(HostState& state, HostSink& sink) {
  {
    std::lock_guard lock(state.mu);
    if (state.phase != HostPhase::kPaused) state.phase = HostPhase::kRunning;
  }
  sink.OnPhase(CurrentPhase(state));
  sink.OnLog("session started", false);
}

// The link closed before a session ran: stops the robot after an emergency stop and ends
// the log.
void EndWithoutSession(app::LiveRobot& link, const HostState& state, HostSink& sink) {
  if (state.emergency.load()) {
    if (Result<Pose2> stopped = link.robot().Stop(); !stopped.ok()) {
      sink.OnLog("could not stop the robot: " + stopped.error().ToString(), true);
    }
  }
  link.EndWithoutSession("stopped", "disconnected before a session started");
  sink.OnLog("disconnected", false);
}

// One session on the open link, as app::RunSessionCore with a view's hooks, then the robot
// stopped (however the session ended, unless the link is gone) and the metrics written.
app::RunSummary RunSession(app::LiveRobot& link, HostState& state, HostSink& sink,
                           const std::function<void()>& keep_alive, const std::function<void()>& report_link) {
  app::CoreInputs in = link.SessionInputs(&state.end_requested);
  StopAtOnce stop_at_once(*in.robot, state.emergency, [&] {
    if (Result<Pose2> stopped = link.robot().Stop(); !stopped.ok()) {
      sink.OnLog("could not stop the robot: " + stopped.error().ToString(), true);
    }
  });
  in.robot = &stop_at_once;
  ViewHooks hooks;
  hooks.publish = [&](std::shared_ptr<const ViewSnapshot> v) { sink.OnSnapshot(std::move(v)); };
  hooks.log = [&](const std::string& line, bool error) { sink.OnLog(line, error); };
  hooks.before_step = [&] {
    WaitWhilePaused(state, sink, keep_alive);
    report_link();
  };
  app::RunSummary summary = RunViewSessionCore(in, hooks, link.world());
  link.Finish(summary, [&](const std::string& line) { sink.OnLog(line, true); });
  return summary;
}

}  // namespace

void RunLiveConnection(app::RunOptions options, HostState& state, HostSink& sink) {
  // The stream's reads report the link's state now and then, also during long commands;
  // declared before the link, which holds the stream, so that it outlives it.
  std::function<void()> report_link;
  // The link's own changes (a reconnect and its deadline), kept for every report after.
  std::optional<std::chrono::steady_clock::time_point> reconnect_deadline;
  bool lost_for_good = false;
  app::LiveRobotHooks live_hooks;
  live_hooks.link_changed = [&](const app::LinkChange& c) {
    // A connection's own state change is reported as it is; the reconnect's state stays.
    if (c.kind != app::LinkChange::Kind::kState) {
      reconnect_deadline.reset();
      if (c.kind == app::LinkChange::Kind::kReconnecting) {
        reconnect_deadline = std::chrono::steady_clock::now() +
                             std::chrono::duration_cast<std::chrono::steady_clock::duration>(c.left);
      }
      lost_for_good = c.kind == app::LinkChange::Kind::kLostForGood;
    }
    if (report_link) report_link();
  };
  live_hooks.info = [&](const std::string& line) { sink.OnLog(line, false); };
  live_hooks.wrap_stream = [&](std::unique_ptr<ByteStream> s) -> std::unique_ptr<ByteStream> {
    return std::make_unique<ReportingStream>(std::move(s), report_link);
  };
  Result<std::unique_ptr<app::LiveRobot>> opened =
      app::LiveRobot::Open(options, kProgram, &state.emergency, live_hooks);
  if (!opened.ok()) {
    sink.OnLog(opened.error().message, true);
    sink.OnLink({});
    return;
  }
  app::LiveRobot& link = **opened;
  app::RobotLink& robot = link.robot();
  const auto report = [&] {
    LinkReport r;
    r.open = true;
    r.state = robot.state();
    r.stats = robot.stats();
    r.endpoint = robot.endpoint();
    if (reconnect_deadline) {
      r.reconnecting = true;
      r.reconnect_left_s = std::max(
          0.0, std::chrono::duration<double>(*reconnect_deadline - std::chrono::steady_clock::now()).count());
    }
    r.lost_for_good = lost_for_good;
    if (lost_for_good) r.state = protocol::LinkState::kLost;
    r.battery_v = robot.battery_v();
    r.tacho = robot.tacho();
    r.capabilities = robot.hello().capabilities;
    return r;
  };
  report_link = [&] { sink.OnLink(report()); };
  EnterPhase(state, sink, HostPhase::kConnected);
  report_link();
  const auto keep_alive = [&] {
    if (Status s = robot.Poll(); !s.ok()) sink.OnLog("link: " + s.error().ToString(), true);
    report_link();
  };

  if (!WaitForStart(state, sink, keep_alive, [&](RobotCheck c) { return RunCheck(robot, c, sink); })) {
    EndWithoutSession(link, state, sink);
    report_link = nullptr;
    sink.OnLink({});
    return;
  }
  EnterSession(state, sink);
  const app::RunSummary summary = RunSession(link, state, sink, keep_alive, report_link);
  LinkReport last = report();
  report_link = nullptr;
  sink.OnLog(std::string("session ") + app::ToString(summary.end) + ": " + summary.message + "; outputs in " +
                 link.paths().dir,
             summary.end == app::RunEnd::kFailed || summary.end == app::RunEnd::kLinkLost);
  sink.OnSummary(summary);
  last.open = false;
  sink.OnLink(last);
}

}  // namespace nxtmap::host
