#pragma once
// A live robot, connected but with no session yet (session_runner.h steps 1-5): the config
// (file, then the RunOptions on top, written out and read back, the map set's memory
// checked), the endpoint and, for sim:WORLD, the world and the simulated robot in process;
// the output folder claimed (output_folder.h) and its session.log held in memory (header,
// effective config); the RobotLink (robot_link.h) and its handshake; only then the log
// written to the folder and metrics.json started. A run that fails before the robot
// answered leaves the folder as it was. The headless runner opens one and runs the session
// at once; the GUI opens one on Connect and keeps it alive (RobotLink::Poll) until Start.
// With RunOptions::continue_log it opens a continued session (continuation.h): the earlier
// log's config and seed, its records carried into the new log, a simulated robot placed
// where the earlier one was left, and a session that replays that log before the robot goes
// on. Used by one thread at a time.

#include <atomic>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/byte_stream.h"
#include "common/clock.h"
#include "common/world/world.h"
#include "protocol/hello_proof.h"
#include "protocol/transport/endpoint_uri.h"
#include "server/app/formats/session_log.h"
#include "server/app/robot/robot_link.h"
#include "server/app/robot/sim_host.h"
#include "server/app/run/app_config.h"
#include "server/app/run/continuation.h"
#include "server/app/run/output_folder.h"
#include "server/app/run/session_core.h"
#include "server/app/run/session_outputs.h"

namespace nxtmap::app {

struct LiveRobotHooks {
  RobotLink::Info info;  // progress lines and warnings ("connected to ...")
  // Optional: wraps every stream the link opens (the GUI reports the link's state from it).
  std::function<std::unique_ptr<ByteStream>(std::unique_ptr<ByteStream>)> wrap_stream;
  // Optional: the link's own changes (RobotLinkOptions::on_change).
  std::function<void(const LinkChange&)> link_changed;
};

class LiveRobot {
 public:
  // `program` goes into the log's header and metrics.json; `stop` (may be null, must
  // outlive this) cuts the robot's current command short and ends a reconnect. An error
  // names what failed (the option, the key or the endpoint); `failure` (may be null) is
  // set to the kind of step that failed.
  static Result<std::unique_ptr<LiveRobot>> Open(const RunOptions& options, std::string program,
                                                 const std::atomic<bool>* stop,
                                                 LiveRobotHooks hooks,
                                                 StartFailure* failure = nullptr);
  ~LiveRobot();
  LiveRobot(const LiveRobot&) = delete;
  LiveRobot& operator=(const LiveRobot&) = delete;

  const AppConfig& config() const { return config_; }
  // The simulated world (sim:WORLD), else null.
  const std::shared_ptr<const world::World>& world() const { return world_; }
  const OutputPaths& paths() const { return paths_; }
  const std::string& robot_uri() const { return robot_uri_; }
  SessionLogWriter& log() { return *log_; }
  RobotLink& robot() { return *robot_; }

  // The robot's clock (the simulator's), or wall time since StartSessionClock (or the open).
  double RobotTimeS() const;
  void StartSessionClock() { session_start_ = std::chrono::steady_clock::now(); }
  // What the session log and trajectory.csv note after sweep `index` (session_core.h).
  SweepNote NoteForSweep(int index) const;
  // The fields of metrics.json known before the session: program, robot, robot_name, world.
  nlohmann::json MetricsBase() const;
  // Adds the link's statistics (frame counters, RTT, reconnects, battery) to `metrics`.
  void AddLinkMetrics(nlohmann::json& metrics) const;
  // CoreInputs for a session on this robot; `stop` ends it before a robot request (a
  // continued session's, once its replay reached the earlier log's end).
  CoreInputs SessionInputs(const std::atomic<bool>* stop);
  // After the session: stops the robot unless the link is lost (a failure goes to `info`),
  // adds the link's statistics to summary.metrics and writes metrics.json again.
  void Finish(RunSummary& summary, const RobotLink::Info& info);
  // The link closes before a session ran (the GUI's Disconnect): the log's end record and
  // metrics.json say so.
  void EndWithoutSession(const std::string& reason, const std::string& message);

 private:
  LiveRobot() = default;
  // The steps of Open (live_robot.cpp), in order.
  Status LoadConfig(const RunOptions& options);
  Result<transport::EndpointUri> ResolveRobot(const RunOptions& options);
  Result<std::string> FixConfig();
  Status ClaimOutputs(const RunOptions& options);
  Result<RobotLink::Opener> MakeOpener(const RunOptions& options, const transport::EndpointUri& uri,
                                       const LiveRobotHooks& hooks);
  Status ConnectLink(const RunOptions& options, const transport::EndpointUri& uri,
                     const std::atomic<bool>* stop, const LiveRobotHooks& hooks);
  Status WriteOutputs();
  void ApplyRobotSensorDescription(const RobotLink::Info& info);
  // metrics.json before the session: the base, the config's maps and seed, the link.
  nlohmann::json MetricsBeforeSession(const std::string& end, const std::string& message) const;

  AppConfig config_;
  std::string effective_yaml_;  // a new session's log record of config_
  SonarSettings sonar_;         // the sonar values in force and their sources
  std::optional<protocol::TokenKey> token_;
  std::shared_ptr<const world::World> world_;
  OutputFolder folder_;
  OutputPaths paths_;
  std::string robot_uri_;
  std::string program_;
  RobotLink::Info info_;  // the hooks' info lines
  SteadyClock clock_;
  std::chrono::steady_clock::time_point session_start_ = std::chrono::steady_clock::now();
  std::unique_ptr<Continuation> continuation_;  // --continue, else null
  // Destroyed in reverse order: the link (its connection and stream), the simulator, the log.
  std::unique_ptr<SessionLogWriter> log_;
  std::unique_ptr<SimHost> sim_host_;
  std::unique_ptr<RobotLink> robot_;
};

}  // namespace nxtmap::app
