#pragma once
// A live robot, opened for the GUI as the headless server opens one
// (server/app/session_runner.cpp, steps 1-4; unlike app::RobotLink it does not reconnect,
// but it keeps the Connection reachable, so the GUI can poll it while idle or paused and
// report its state): the config (file, then the overrides), the
// endpoint and, for sim:WORLD, the world and the simulated robot in process; the output
// folder and its session.log (header, effective config); the link, its handshake, and a
// frame tap into the log. Owned and used by the worker thread only.

#include <functional>
#include <memory>
#include <string>

#include "common/clock.h"
#include "gui/view_snapshot.h"
#include "protocol/connection.h"
#include "server/app/app_config.h"
#include "server/app/session_log.h"
#include "server/app/session_outputs.h"
#include "server/app/session_runner.h"
#include "server/app/sim_host.h"

namespace nxtmap::gui {

struct LinkReport;

class LiveLink {
 public:
  // `note` gets progress lines ("connecting to ..."). An error names what failed.
  static Result<std::unique_ptr<LiveLink>> Open(const app::RunOptions& options,
                                                 const std::function<void(const std::string&)>& note);
  ~LiveLink();
  LiveLink(const LiveLink&) = delete;
  LiveLink& operator=(const LiveLink&) = delete;

  const app::AppConfig& config() const { return config_; }
  const std::shared_ptr<const sim::World>& world() const { return world_; }
  const app::OutputPaths& paths() const { return paths_; }
  const std::string& robot_uri() const { return robot_uri_; }
  const std::string& robot_name() const { return robot_name_; }
  protocol::Connection& connection() { return *connection_; }
  app::SessionLogWriter& log() { return *log_; }

  // The link's state and statistics now.
  LinkReport Report() const;
  // Called now and then while the connection waits for the robot (a long move or sweep).
  void SetReporter(std::function<void()> report);
  // The robot's clock (the simulator's), or wall time since StartSessionClock (or the open).
  double RobotTimeS() const;
  void StartSessionClock() { session_start_ = std::chrono::steady_clock::now(); }
  // What the session log and trajectory.csv note after sweep `index` (session_core.h).
  app::SweepNote NoteForSweep(int index) const;

  class ReportingStream;

 private:
  LiveLink() = default;

  app::AppConfig config_;
  std::shared_ptr<const sim::World> world_;
  app::OutputPaths paths_;
  std::string robot_uri_;
  std::string robot_name_;
  SteadyClock clock_;
  std::chrono::steady_clock::time_point session_start_ = std::chrono::steady_clock::now();
  // Destroyed in reverse order: the connection, its stream, the simulator, the log.
  std::unique_ptr<app::SessionLogWriter> log_;
  std::unique_ptr<app::SimHost> sim_host_;
  std::unique_ptr<ReportingStream> stream_;
  std::unique_ptr<protocol::Connection> connection_;
};

}  // namespace nxtmap::gui
