#pragma once
// What a SessionHost (session_host.h) reports to its front end, and the interface it
// reports through: the phase, the link's state, log lines, every step's view of the
// session, the summary at the end and, in a replay, where it is.

#include <memory>
#include <optional>
#include <string>

#include "protocol/connection.h"
#include "server/app/host/host_phase.h"
#include "server/app/host/robot_check.h"
#include "server/app/host/view_snapshot.h"
#include "server/app/run/session_runner.h"

namespace nxtmap::host {

struct LinkReport {
  bool open = false;  // false: no link (before Connect, after the end)
  protocol::LinkState state = protocol::LinkState::kConnecting;
  protocol::LinkStats stats;
  std::string endpoint;
  // A lost link being reopened (app::LinkChange), with the reconnect time left when this
  // was reported; `state` is then the old link's.
  bool reconnecting = false;
  double reconnect_left_s = 0.0;
  bool lost_for_good = false;  // no new link came within the reconnect time
  // The robot's last battery report (volts) and its wheels, once it answered the handshake.
  std::optional<double> battery_v;
  std::optional<protocol::Capabilities> capabilities;
  // The robot's last wheel rotation counts (TACHO_REPORT, degrees); nullopt: none came.
  std::optional<protocol::TachoReport> tacho;
};

// Where a replay is, reported before each of its steps and when a hold begins.
struct ReplayProgress {
  int step = 0;   // the log's commands replayed so far (app::ReplayStep::index)
  int steps = 0;  // the log's commands
  // The robot's clock at the next step and at the log's end (app::ReplayStep), by which
  // the replay is paced.
  double robot_time_s = 0.0;
  double robot_end_s = 0.0;
  bool paused = false;   // paused by the user (Pause, or StepReplay)
  bool holding = false;  // waiting before the next step for Resume, StepReplay or a seek
  bool seeking = false;  // running to a seek target as fast as possible
};

// Called on the host's thread (and, for the phase and log lines of a request, on the
// caller's); implementations must not block for long.
class HostSink {
 public:
  virtual ~HostSink() = default;
  virtual void OnPhase(HostPhase phase) = 0;
  virtual void OnLink(const LinkReport& report) = 0;
  virtual void OnLog(const std::string& line, bool error) = 0;
  virtual void OnSnapshot(std::shared_ptr<const ViewSnapshot> snapshot) = 0;
  // A session or a replay ended (its outputs are written).
  virtual void OnSummary(const app::RunSummary& summary) = 0;
  virtual void OnReplayProgress(const ReplayProgress& progress) { (void)progress; }
  // A robot check ended (robot_check.h); its text is logged as well.
  virtual void OnCheck(const CheckResult& result) { (void)result; }
};

}  // namespace nxtmap::host
