#include "server/app/session_runner.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "common/angle.h"
#include "protocol/connection.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/open.h"
#include "server/app/app_config.h"
#include "server/app/robot_link.h"
#include "server/app/session_core.h"
#include "server/app/sim_host.h"

namespace nxtmap::app {
namespace {

constexpr const char* kProgram = "nxtmap-server 0.1.0";

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

nlohmann::json LinkJson(const protocol::LinkStats& s) {
  return {{"frames_sent", s.frames_sent},       {"frames_received", s.frames_received},
          {"retransmits", s.retransmits},       {"crc_errors", s.crc_errors},
          {"framing_errors", s.framing_errors}, {"seq_gaps", s.seq_gaps},
          {"duplicates", s.duplicates},         {"smoothed_rtt_s", s.smoothed_rtt_s}};
}

}  // namespace

const char* ToString(RunEnd end) {
  switch (end) {
    case RunEnd::kFinished:
      return "finished";
    case RunEnd::kStopped:
      return "stopped";
    case RunEnd::kLinkLost:
      return "link-lost";
    case RunEnd::kFailed:
      return "failed";
  }
  return "?";
}

std::string DefaultOutDir() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "out/session-%Y%m%d-%H%M%S", &tm);
  return buf;
}

SessionRunner::SessionRunner(RunOptions options) : options_(std::move(options)) {}

Result<RunSummary> SessionRunner::Run() {
  const auto info = [&](const std::string& line) {
    if (observer_ != nullptr) observer_->OnInfo(line);
  };

  // 1. The config: file, then the command line on top; then written out and read back, so
  // the session runs on exactly the options its log records (a replay reads the same text).
  AppConfig config;
  try {
    if (!options_.config_path.empty()) config = LoadAppConfigFile(options_.config_path);
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  if (options_.seed) config.session.seed = *options_.seed;
  if (options_.particles) {
    if (*options_.particles <= 0) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--particles: must be > 0, got " + std::to_string(*options_.particles));
    }
    config.session.mapping.map_count = *options_.particles;
  }
  if (options_.connect_timeout_override)
    config.connect_timeout = *options_.connect_timeout_override;

  // 2. The robot endpoint; in simulation the world, whose start is the centre node so that
  // the map's frame is the world's frame.
  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(options_.robot);
  if (!uri.ok()) return MakeError(ErrorCode::kInvalidArgument, "--robot: " + uri.error().message);
  std::optional<sim::World> world;
  if (uri->kind == transport::EndpointKind::kSim) {
    Result<sim::World> w = sim::LoadWorld(uri->world);
    if (!w.ok())
      return MakeError(w.error().code, "--robot " + options_.robot + ": " + w.error().message);
    world = std::move(w).value();
    config.session.explore.area.centre = world->start.Position();
    if (std::abs(world->start.theta) > 1e-9) {
      info("warning: the world's start heading is " + std::to_string(RadToDeg(world->start.theta)) +
           " deg; the maps start at heading 0, so the map is rotated against the world");
    }
  } else if (uri->kind == transport::EndpointKind::kTcpListen) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--robot: " + options_.robot +
                         " is a listening endpoint; the server connects to the robot");
  }
  const std::string effective_yaml = AppConfigToYaml(config);
  try {
    config = ParseAppConfigText(effective_yaml, "effective config");
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }

  // 3. The output folder and the session log, before anything talks to the robot.
  const std::string out_dir = options_.out_dir.empty() ? DefaultOutDir() : options_.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    return MakeError(ErrorCode::kInvalidArgument, "--out " + out_dir +
                                                      ": cannot create the folder" +
                                                      (ec ? ": " + ec.message() : std::string()));
  }
  const OutputPaths paths = OutputPaths::In(out_dir);
  SteadyClock clock;
  Result<std::unique_ptr<SessionLogWriter>> log_opened =
      SessionLogWriter::Open(paths.session_log, clock);
  if (!log_opened.ok()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--out " + out_dir + ": " + log_opened.error().message);
  }
  SessionLogWriter& log = **log_opened;
  log.WriteHeader({kProgram, options_.robot, UtcNow()});
  log.WriteConfig(config.session.seed, effective_yaml);

  // 4. The link: the simulated robot's stream once, or the endpoint, opened again after
  // a drop (robot_link.h).
  std::unique_ptr<SimHost> sim_host;
  RobotLink::Opener opener;
  RobotLinkOptions link_options{config.connect_timeout, config.reconnect_for, config.robot};
  if (world) {
    Result<std::unique_ptr<SimHost>> host =
        SimHost::Start(*world, {config.session.seed, options_.realtime_sim});
    if (!host.ok()) return host.error();
    sim_host = std::move(host).value();
    opener = [&sim_host](Duration) -> Result<std::unique_ptr<ByteStream>> {
      std::unique_ptr<ByteStream> stream = sim_host->TakeServerStream();
      if (!stream) return MakeError(ErrorCode::kDisconnected, "the simulated robot's link is gone");
      return stream;
    };
    link_options.reconnect_for = Duration::zero();  // nothing to reconnect to in process
  } else {
    opener = [uri = *uri](Duration timeout) { return transport::Open(uri, timeout); };
  }
  Result<std::unique_ptr<RobotLink>> linked =
      RobotLink::Connect(opener, link_options, log, clock, &stop_, info);
  if (!linked.ok()) {
    log.WriteEnd("failed", linked.error().ToString());
    return MakeError(linked.error().code, "cannot reach the robot at " + options_.robot + ": " +
                                              linked.error().ToString());
  }
  RobotLink& robot = **linked;
  const protocol::HelloAck ack = robot.hello();
  info("connected to " + ack.name + " at " + options_.robot + "; writing to " + out_dir);
  if (!ack.capabilities.can_move) {
    log.WriteEnd("failed", "the robot cannot move");
    return MakeError(ErrorCode::kUnsupported,
                     "the robot at " + options_.robot +
                         " says it cannot move (a bench rig): no session possible");
  }

  // 5. The session.
  const auto wall_start = std::chrono::steady_clock::now();
  const auto robot_time = [&]() -> double {
    if (sim_host) return sim_host->Truth().robot_time_s;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  CoreInputs in;
  in.config = config;
  in.robot = &robot;
  in.world = world ? &*world : nullptr;
  in.paths = paths;
  in.log = &log;
  in.note_for_sweep = [&](int index) {
    SweepNote note;
    note.index = index;
    note.t_ns = log.SinceStartNs(clock.Now());
    if (sim_host) {
      const SimTruth truth = sim_host->Truth();
      note.robot_time_s = truth.robot_time_s;
      note.truth = truth.true_pose;
    } else {
      note.robot_time_s = robot_time();
    }
    return note;
  };
  in.robot_time_s = robot_time;
  in.stop = &stop_;
  in.observer = observer_;
  in.metrics_base = {{"program", kProgram},
                     {"robot", options_.robot},
                     {"robot_name", ack.name},
                     {"world", world ? nlohmann::json(world->name) : nlohmann::json(nullptr)}};
  RunSummary summary = RunSessionCore(in);

  // 6. Stop the robot (the session is over however it ended) unless the link is gone.
  if (summary.end != RunEnd::kLinkLost) {
    if (Result<Pose2> stopped = robot.Stop(); !stopped.ok()) {
      info("warning: could not stop the robot: " + stopped.error().ToString());
    }
  }
  summary.metrics["link"] = LinkJson(robot.stats());
  summary.metrics["link"]["reconnects"] = robot.reconnects();
  if (Status s = WriteJson(paths.metrics_json, summary.metrics); !s.ok()) {
    info("warning: " + s.error().ToString());
  }
  return summary;
}

}  // namespace nxtmap::app
