#include "server/app/live_robot.h"

#include <cmath>
#include <ctime>
#include <filesystem>

#include "common/angle.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/open.h"

namespace nxtmap::app {
namespace {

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

LiveRobot::~LiveRobot() = default;

Result<std::unique_ptr<LiveRobot>> LiveRobot::Open(const RunOptions& options, std::string program,
                                                   const std::atomic<bool>* stop,
                                                   LiveRobotHooks hooks) {
  const auto info = [&](const std::string& line) {
    if (hooks.info) hooks.info(line);
  };
  std::unique_ptr<LiveRobot> live(new LiveRobot());
  live->robot_uri_ = options.robot;
  live->program_ = std::move(program);

  // 1. The config: file, then the command line on top; then written out and read back, so
  // the session runs on exactly the options its log records (a replay reads the same text).
  AppConfig& config = live->config_;
  try {
    if (!options.config_path.empty()) config = LoadAppConfigFile(options.config_path);
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  if (options.seed) config.session.seed = *options.seed;
  if (options.particles) {
    if (*options.particles <= 0) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--particles: must be > 0, got " + std::to_string(*options.particles));
    }
    config.session.mapping.map_count = *options.particles;
  }
  if (options.connect_timeout_override) config.connect_timeout = *options.connect_timeout_override;

  // 2. The robot endpoint; in simulation the world, whose start pose is the centre node and
  // the start heading, so that the map's frame is the world's frame.
  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(options.robot);
  if (!uri.ok()) return MakeError(ErrorCode::kInvalidArgument, "--robot: " + uri.error().message);
  if (uri->kind == transport::EndpointKind::kSim) {
    Result<sim::World> w = sim::LoadWorld(uri->world);
    if (!w.ok())
      return MakeError(w.error().code, "--robot " + options.robot + ": " + w.error().message);
    live->world_ = std::make_shared<const sim::World>(std::move(w).value());
    config.session.explore.area.centre = live->world_->start.Position();
    config.session.start_heading_rad = NormaliseAngle(live->world_->start.theta);
  } else if (uri->kind == transport::EndpointKind::kTcpListen) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--robot: " + options.robot +
                         " is a listening endpoint; the server connects to the robot");
  }
  const std::string effective_yaml = AppConfigToYaml(config);
  try {
    config = ParseAppConfigText(effective_yaml, "effective config");
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }

  // 3. The output folder and the session log, before anything talks to the robot.
  const std::string out_dir = options.out_dir.empty() ? DefaultOutDir() : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    return MakeError(ErrorCode::kInvalidArgument, "--out " + out_dir +
                                                      ": cannot create the folder" +
                                                      (ec ? ": " + ec.message() : std::string()));
  }
  live->paths_ = OutputPaths::In(out_dir);
  Result<std::unique_ptr<SessionLogWriter>> log_opened =
      SessionLogWriter::Open(live->paths_.session_log, live->clock_);
  if (!log_opened.ok()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--out " + out_dir + ": " + log_opened.error().message);
  }
  live->log_ = std::move(log_opened).value();
  SessionLogWriter& log = *live->log_;
  log.WriteHeader({live->program_, options.robot, UtcNow()});
  log.WriteConfig(config.session.seed, effective_yaml);

  // 4. The link: the simulated robot's stream once, or the endpoint, opened again after
  // a drop (robot_link.h).
  info("connecting to " + options.robot);
  const auto wrap = [wrap_stream = hooks.wrap_stream](std::unique_ptr<ByteStream> s) {
    return wrap_stream ? wrap_stream(std::move(s)) : std::move(s);
  };
  RobotLink::Opener opener;
  RobotLinkOptions link_options{config.connect_timeout, config.reconnect_for, config.robot};
  if (live->world_) {
    Result<std::unique_ptr<SimHost>> host =
        SimHost::Start(*live->world_, {config.session.seed, options.realtime_sim, config.sim});
    if (!host.ok()) return host.error();
    live->sim_host_ = std::move(host).value();
    opener = [host = live->sim_host_.get(), wrap](Duration) -> Result<std::unique_ptr<ByteStream>> {
      std::unique_ptr<ByteStream> stream = host->TakeServerStream();
      if (!stream) return MakeError(ErrorCode::kDisconnected, "the simulated robot's link is gone");
      return wrap(std::move(stream));
    };
    link_options.reconnect_for = Duration::zero();  // nothing to reconnect to in process
  } else {
    opener = [uri = *uri, wrap](Duration timeout) -> Result<std::unique_ptr<ByteStream>> {
      Result<std::unique_ptr<ByteStream>> stream = transport::Open(uri, timeout);
      if (!stream.ok()) return stream.error();
      return wrap(std::move(stream).value());
    };
  }
  Result<std::unique_ptr<RobotLink>> linked =
      RobotLink::Connect(opener, link_options, log, live->clock_, stop, hooks.info);
  if (!linked.ok()) {
    log.WriteEnd("failed", linked.error().ToString());
    return MakeError(linked.error().code, "cannot reach the robot at " + options.robot + ": " +
                                              linked.error().ToString());
  }
  live->robot_ = std::move(linked).value();
  const protocol::HelloAck& ack = live->robot_->hello();
  info("connected to " + ack.name + " at " + options.robot + "; writing to " + out_dir);
  if (!ack.capabilities.can_move) {
    log.WriteEnd("failed", "the robot cannot move");
    return MakeError(ErrorCode::kUnsupported,
                     "the robot at " + options.robot +
                         " says it cannot move (a bench rig): no session possible");
  }
  return live;
}

double LiveRobot::RobotTimeS() const {
  if (sim_host_) return sim_host_->Truth().robot_time_s;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start_).count();
}

SweepNote LiveRobot::NoteForSweep(int index) const {
  SweepNote note;
  note.index = index;
  note.t_ns = log_->SinceStartNs(clock_.Now());
  if (sim_host_) {
    const SimTruth truth = sim_host_->Truth();
    note.robot_time_s = truth.robot_time_s;
    note.truth = truth.true_pose;
  } else {
    note.robot_time_s = RobotTimeS();
  }
  return note;
}

nlohmann::json LiveRobot::MetricsBase() const {
  return {{"program", program_},
          {"robot", robot_uri_},
          {"robot_name", robot_->hello().name},
          {"world", world_ ? nlohmann::json(world_->name) : nlohmann::json(nullptr)}};
}

CoreInputs LiveRobot::SessionInputs(const std::atomic<bool>* stop) {
  StartSessionClock();
  CoreInputs in;
  in.config = config_;
  in.robot = robot_.get();
  in.world = world_.get();
  in.paths = paths_;
  in.log = log_.get();
  in.note_for_sweep = [this](int index) { return NoteForSweep(index); };
  in.robot_time_s = [this] { return RobotTimeS(); };
  in.stop = stop;
  in.metrics_base = MetricsBase();
  return in;
}

void LiveRobot::Finish(RunSummary& summary, const RobotLink::Info& info) {
  if (summary.end != RunEnd::kLinkLost) {
    if (Result<Pose2> stopped = robot_->Stop(); !stopped.ok()) {
      if (info) info("warning: could not stop the robot: " + stopped.error().ToString());
    }
  }
  summary.metrics["link"] = LinkJson(robot_->stats());
  summary.metrics["link"]["reconnects"] = robot_->reconnects();
  if (Status s = WriteJson(paths_.metrics_json, summary.metrics); !s.ok()) {
    if (info) info("warning: " + s.error().ToString());
  }
}

}  // namespace nxtmap::app
