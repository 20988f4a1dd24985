#include "server/app/run/live_robot.h"

#include <cmath>
#include <ctime>
#include <filesystem>

#include "common/angle.h"
#include "common/check.h"
#include "server/session/presets.h"
#include "common/world/arenas.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/token_file.h"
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

// The steps of Open, in order; each names what failed in its error, and the step says
// which kind of failure it is (StartFailure).
Result<std::unique_ptr<LiveRobot>> LiveRobot::Open(const RunOptions& options, std::string program,
                                                   const std::atomic<bool>* stop,
                                                   LiveRobotHooks hooks, StartFailure* failure) {
  const auto failed = [failure](StartFailure kind, Error error) {
    if (failure != nullptr) *failure = kind;
    return error;
  };
  std::unique_ptr<LiveRobot> live(new LiveRobot());
  live->robot_uri_ = options.robot;
  live->program_ = std::move(program);
  live->info_ = hooks.info;
  if (!options.continue_log.empty()) {
    Result<std::unique_ptr<Continuation>> c = Continuation::ForRun(options, hooks.info);
    if (!c.ok()) return failed(StartFailure::kBadInput, c.error());
    live->continuation_ = std::move(c).value();
  }
  if (Status s = live->LoadConfig(options); !s.ok()) {
    return failed(StartFailure::kBadInput, s.error());
  }
  Result<transport::EndpointUri> uri = live->ResolveRobot(options);
  if (!uri.ok()) return failed(StartFailure::kBadInput, uri.error());
  // Fixed now so that a bad config is refused before anything is claimed or connected; fixed
  // again once the robot has described its sonar (ApplyRobotSensorDescription).
  if (Result<std::string> fixed = live->FixConfig(); !fixed.ok()) {
    return failed(StartFailure::kBadInput, fixed.error());
  }
  if (Status s = live->ClaimOutputs(options); !s.ok()) {
    return failed(StartFailure::kBadInput, s.error());
  }
  // From here on a failure leaves the folder as it was: the log is still held in memory.
  const auto give_up = [&](StartFailure kind, Error error) {
    live->robot_.reset();
    live->folder_.Release();
    return failed(kind, std::move(error));
  };
  if (Status s = live->ConnectLink(options, *uri, stop, hooks); !s.ok()) {
    return give_up(StartFailure::kUnreachable, s.error());
  }
  if (!live->robot_->hello().capabilities.can_move) {
    return give_up(StartFailure::kFailed,
                   MakeError(ErrorCode::kUnsupported,
                             "the robot at " + options.robot +
                                 " says it cannot move (a bench rig): no session possible; "
                                 "nothing was written"));
  }
  live->ApplyRobotSensorDescription(hooks.info);
  if (Status s = live->WriteOutputs(); !s.ok()) return give_up(StartFailure::kFailed, s.error());
  return live;
}

// 1. The config: the file, then the command line on top; a continued session's is its
// earlier log's, with only the link's settings on top.
Status LiveRobot::LoadConfig(const RunOptions& options) {
  try {
    if (continuation_) {
      config_ = continuation_->config();
    } else if (!options.config_path.empty()) {
      config_ = LoadAppConfigFile(options.config_path);
    }
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  if (!options.token_file.empty()) {
    Result<protocol::TokenKey> key = protocol::ReadTokenFile(options.token_file);
    if (!key.ok()) return key.error();
    token_ = *key;
  }
  if (Status s = ApplyRunOverrides(config_, options.particles, options.seed); !s.ok()) return s.error();
  if (options.connect_timeout_override) config_.connect_timeout = *options.connect_timeout_override;
  if (options.memory_limit_mb) config_.memory_limit_mb = *options.memory_limit_mb;
  // Before anything is allocated: the map set must fit the memory limit.
  return CheckMemory(config_);
}

// 2. The robot endpoint; in simulation the world, whose start pose is the centre node and
// the start heading, so that the map's frame is the world's frame.
Result<transport::EndpointUri> LiveRobot::ResolveRobot(const RunOptions& options) {
  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(options.robot);
  if (!uri.ok()) return MakeError(ErrorCode::kInvalidArgument, "--robot: " + uri.error().message);
  if (uri->kind == transport::EndpointKind::kSim) {
    Result<world::World> w = world::LoadWorld(uri->world);
    if (!w.ok())
      return MakeError(w.error().code, "--robot " + options.robot + ": " + w.error().message);
    world_ = std::make_shared<const world::World>(std::move(w).value());
    if (!continuation_) {  // a continued session's frame is its earlier one's, as logged
      config_.session.explore.area.centre = world_->start.Position();
      config_.session.start_heading_rad = NormaliseAngle(world_->start.theta);
    }
  } else if (uri->kind == transport::EndpointKind::kTcpListen) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--robot: " + options.robot +
                         " is a listening endpoint; the server connects to the robot");
  }
  return uri;
}

// The config written out and read back, so the session runs on exactly the options its
// log records (a replay reads the same text); returns that text.
Result<std::string> LiveRobot::FixConfig() {
  // A continued session runs the text its earlier log records, read by LoggedConfig.
  if (continuation_) return continuation_->log().config_yaml;
  std::string effective_yaml = AppConfigToYaml(config_);
  const SonarKeysSet keys = config_.sonar_keys;
  try {
    config_ = ParseAppConfigText(effective_yaml, "effective config");
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  config_.sonar_keys = keys;
  return effective_yaml;
}

// 4b. The robot described its sonar: its range and cone become the model's where neither the
// config nor the seed preset sets them; the config is fixed again, and the log's record of
// it says where each sonar value came from.
void LiveRobot::ApplyRobotSensorDescription(const RobotLink::Info& info) {
  if (continuation_) {  // the earlier session's values stay (its log's config sets them all)
    SessionOptions unchanged = config_.session;
    sonar_ = ApplyRobotSensor(unchanged, {true, true}, robot_->hello().capabilities);
    if (info) info("continuing with the earlier session's " + sonar_.Describe(config_.session));
    return;
  }
  sonar_ = ApplyRobotSensor(config_.session, config_.sonar_keys, robot_->hello().capabilities);
  Result<std::string> fixed = FixConfig();
  // The values were read from a valid config and a checked description: this holds.
  NXTMAP_CHECK(fixed.ok(), "the sonar description made the config invalid");
  effective_yaml_ = *fixed + "# " + sonar_.Describe(config_.session) + "\n";
  if (info) info(sonar_.Describe(config_.session));
}

// 3. The output folder, claimed (output_folder.h: never an earlier session's unless
// --overwrite, a fresh one by default), and the session log, held in memory until the robot
// has answered.
Status LiveRobot::ClaimOutputs(const RunOptions& options) {
  Result<OutputFolder> folder = OutputFolder::Claim(options.out_dir, options.overwrite);
  if (!folder.ok()) return folder.error();
  folder_ = std::move(folder).value();
  paths_ = OutputPaths::In(folder_.dir());
  log_ = SessionLogWriter::Held(clock_);
  if (!continuation_) {
    log_->WriteHeader({program_, options.robot, UtcNow()});
    return Status::Ok();
  }
  log_->WriteHeader({program_, options.robot, UtcNow(), kContinuedSessionLogVersion});
  return continuation_->WriteLogStart(*log_, world_ ? continuation_->SimStart() : std::nullopt);
}

// How the link opens a stream: the simulated robot's stream once (started here), or the
// endpoint, opened again after a drop (robot_link.h).
Result<RobotLink::Opener> LiveRobot::MakeOpener(const RunOptions& options,
                                                const transport::EndpointUri& uri,
                                                const LiveRobotHooks& hooks) {
  const auto wrap = [wrap_stream = hooks.wrap_stream](std::unique_ptr<ByteStream> s) {
    return wrap_stream ? wrap_stream(std::move(s)) : std::move(s);
  };
  if (!world_) {
    return RobotLink::Opener([uri, wrap](Duration timeout) -> Result<std::unique_ptr<ByteStream>> {
      Result<std::unique_ptr<ByteStream>> stream = transport::Open(uri, timeout);
      if (!stream.ok()) return stream.error();
      return wrap(std::move(stream).value());
    });
  }
  // A continued session's simulated robot stands where the earlier log left its robot.
  world::World placed = *world_;
  if (continuation_ && continuation_->SimStart()) placed.start = *continuation_->SimStart();
  Result<std::unique_ptr<SimHost>> host =
      SimHost::Start(placed, {config_.session.seed, options.realtime_sim, config_.sim});
  if (!host.ok()) return host.error();
  sim_host_ = std::move(host).value();
  return RobotLink::Opener(
      [host = sim_host_.get(), wrap](Duration) -> Result<std::unique_ptr<ByteStream>> {
        std::unique_ptr<ByteStream> stream = host->TakeServerStream();
        if (!stream) return MakeError(ErrorCode::kDisconnected, "the simulated robot's link is gone");
        return wrap(std::move(stream));
      });
}

// 4. The link and its handshake (Open then refuses a robot that cannot move).
Status LiveRobot::ConnectLink(const RunOptions& options, const transport::EndpointUri& uri,
                              const std::atomic<bool>* stop, const LiveRobotHooks& hooks) {
  const auto info = [&](const std::string& line) {
    if (hooks.info) hooks.info(line);
  };
  info("connecting to " + options.robot);
  Result<RobotLink::Opener> opener = MakeOpener(options, uri, hooks);
  if (!opener.ok()) return opener.error();
  RobotLinkOptions link_options{config_.connect_timeout, config_.reconnect_for, config_.robot,
                                token_, hooks.link_changed};
  if (world_) link_options.reconnect_for = Duration::zero();  // nothing to reconnect to in process
  Result<std::unique_ptr<RobotLink>> linked =
      RobotLink::Connect(*opener, link_options, *log_, clock_, stop, hooks.info);
  if (!linked.ok()) {
    return MakeError(linked.error().code, "cannot reach the robot at " + options.robot + ": " +
                                              linked.error().ToString() + "; nothing was written");
  }
  robot_ = std::move(linked).value();
  info("connected to " + robot_->hello().name + " at " + options.robot + "; writing to " +
       paths_.dir);
  return Status::Ok();
}

// 5. The robot answered: the earlier session's outputs go (--overwrite), the held log is
// written to the folder (a new file: never over another's), and metrics.json starts.
Status LiveRobot::WriteOutputs() {
  // A continued session's config record went in at the claim, before the earlier records.
  if (!continuation_) log_->WriteConfig(config_.session.seed, effective_yaml_);
  if (Status s = folder_.ClearEarlierOutputs(); !s.ok()) return s;
  if (Status s = log_->Commit(paths_.session_log); !s.ok()) {
    return MakeError(s.error().code, "--out " + paths_.dir + ": " + s.error().message);
  }
  if (Status s =
          WriteJson(paths_.metrics_json,
                    MetricsBeforeSession("running", "connected; the session has not started"));
      !s.ok()) {
    return MakeError(s.error().code, "--out " + paths_.dir + ": " + s.error().message);
  }
  return Status::Ok();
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
          {"world", world_ ? nlohmann::json(world_->name) : nlohmann::json(nullptr)},
          {"preset", ToString(config_.session.preset)},
          {"sonar", sonar_.ToJson()}};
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
  in.add_metrics = [this](nlohmann::json& metrics) { AddLinkMetrics(metrics); };
  if (continuation_) {
    continuation_->Continue(
        in, [this] { (void)robot_->Poll(); },
        [this] {
          StartSessionClock();
          if (info_) {
            info_("the earlier session's log is replayed to its end: going on with the robot at " + robot_uri_);
          }
        });
  }
  return in;
}

void LiveRobot::AddLinkMetrics(nlohmann::json& metrics) const {
  metrics["link"] = LinkJson(robot_->stats());
  metrics["link"]["reconnects"] = robot_->reconnects();
  if (robot_->battery_v()) metrics["battery_v"] = *robot_->battery_v();
}

nlohmann::json LiveRobot::MetricsBeforeSession(const std::string& end,
                                               const std::string& message) const {
  nlohmann::json m = MetricsBase();
  m["end"] = end;
  m["message"] = message;
  m["maps"] = config_.session.mapping.map_count;
  m["seed"] = config_.session.seed;
  m["sweeps"] = 0;
  AddLinkMetrics(m);
  return m;
}

void LiveRobot::Finish(RunSummary& summary, const RobotLink::Info& info) {
  if (continuation_) continuation_->NoteInSummary(summary);
  if (summary.end != RunEnd::kLinkLost) {
    if (Result<Pose2> stopped = robot_->Stop(); !stopped.ok()) {
      if (info) info("warning: could not stop the robot: " + stopped.error().ToString());
    }
  }
  AddLinkMetrics(summary.metrics);
  if (Status s = WriteJson(paths_.metrics_json, summary.metrics); !s.ok()) {
    if (info) info("warning: " + s.error().ToString());
  }
}

void LiveRobot::EndWithoutSession(const std::string& reason, const std::string& message) {
  log_->WriteEnd(reason, message);
  (void)WriteJson(paths_.metrics_json, MetricsBeforeSession(reason, message));
}

}  // namespace nxtmap::app
