#pragma once
// A live robot, opened for the GUI as the headless server opens one
// (server/app/session_runner.cpp, steps 1-4): the config (file, then the overrides), the
// endpoint and, for sim:WORLD, the world and the simulated robot in process; the output
// folder and its session.log (header, effective config); then the link itself is the app's
// RobotLink (server/app/robot_link.h: handshake, frame tap into the log, and a dropped link
// reopened and the command resent within app.reconnect_for_s), whose stream is wrapped so
// the GUI can report the link's state during long commands. Owned and used by the worker
// thread only.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "common/clock.h"
#include "gui/view_snapshot.h"
#include "protocol/connection.h"
#include "server/app/app_config.h"
#include "server/app/robot_link.h"
#include "server/app/session_log.h"
#include "server/app/session_outputs.h"
#include "server/app/session_runner.h"
#include "server/app/sim_host.h"

namespace nxtmap::gui {

struct LinkReport;

class LiveLink {
 public:
  // `note` gets progress lines ("connecting to ..."). An error names what failed.
  // `cut_short` (may be null, must outlive the link) cuts the robot's current command short
  // and ends a reconnect (the emergency stop).
  static Result<std::unique_ptr<LiveLink>> Open(const app::RunOptions& options,
                                                 const std::function<void(const std::string&)>& note,
                                                 const std::atomic<bool>* cut_short);
  ~LiveLink();
  LiveLink(const LiveLink&) = delete;
  LiveLink& operator=(const LiveLink&) = delete;

  const app::AppConfig& config() const { return config_; }
  const std::shared_ptr<const sim::World>& world() const { return world_; }
  const app::OutputPaths& paths() const { return paths_; }
  const std::string& robot_uri() const { return robot_uri_; }
  const std::string& robot_name() const { return robot_name_; }
  app::RobotLink& robot() { return *robot_; }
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
  // Destroyed in reverse order: the link (its connection and stream), the simulator, the log.
  std::unique_ptr<app::SessionLogWriter> log_;
  std::unique_ptr<app::SimHost> sim_host_;
  std::function<void()> report_;
  std::unique_ptr<app::RobotLink> robot_;
};

}  // namespace nxtmap::gui
