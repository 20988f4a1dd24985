#include "gui/live_link.h"

#include <cmath>
#include <ctime>
#include <filesystem>

#include "common/angle.h"
#include "gui/session_worker.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/open.h"

namespace nxtmap::gui {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kProgram = "nxtmap-server 0.1.0 (GUI)";
constexpr auto kLinkReportInterval = std::chrono::milliseconds(200);

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

// Delegates to the real stream and, during the connection's waits, lets the link's state
// be reported now and then (through `report`, which outlives the stream; empty: no report).
class LiveLink::ReportingStream final : public ByteStream {
 public:
  ReportingStream(std::unique_ptr<ByteStream> inner, const std::function<void()>& report)
      : inner_(std::move(inner)), report_(report) {}

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    Result<std::size_t> r = inner_->ReadSome(out, timeout);
    if (report_ && Clock::now() - last_report_ >= kLinkReportInterval) {
      last_report_ = Clock::now();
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
  Clock::time_point last_report_{};
};

LiveLink::~LiveLink() = default;

Result<std::unique_ptr<LiveLink>> LiveLink::Open(const app::RunOptions& options,
                                                   const std::function<void(const std::string&)>& note,
                                                   const std::atomic<bool>* cut_short) {
  std::unique_ptr<LiveLink> link(new LiveLink());
  link->robot_uri_ = options.robot;
  app::AppConfig& config = link->config_;
  try {
    if (!options.config_path.empty()) config = app::LoadAppConfigFile(options.config_path);
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  if (options.seed) config.session.seed = *options.seed;
  if (options.particles) {
    if (*options.particles <= 0) {
      return MakeError(ErrorCode::kInvalidArgument, "maps: must be > 0, got " + std::to_string(*options.particles));
    }
    config.session.mapping.map_count = *options.particles;
  }
  if (options.connect_timeout_override) config.connect_timeout = *options.connect_timeout_override;
  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(options.robot);
  if (!uri.ok()) return MakeError(ErrorCode::kInvalidArgument, "robot: " + uri.error().message);
  if (uri->kind == transport::EndpointKind::kSim) {
    Result<sim::World> w = sim::LoadWorld(uri->world);
    if (!w.ok()) return MakeError(w.error().code, "robot " + options.robot + ": " + w.error().message);
    link->world_ = std::make_shared<const sim::World>(std::move(w).value());
    config.session.explore.area.centre = link->world_->start.Position();
    if (std::abs(link->world_->start.theta) > 1e-9) {
      note("warning: the world's start heading is " + std::to_string(RadToDeg(link->world_->start.theta)) +
           " deg; the maps start at heading 0, so the map is rotated against the world");
    }
  } else if (uri->kind == transport::EndpointKind::kTcpListen) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "robot: " + options.robot + " is a listening endpoint; the server connects to the robot");
  }
  // Written out and read back, so the session runs on exactly what its log records.
  const std::string effective_yaml = app::AppConfigToYaml(config);
  try {
    config = app::ParseAppConfigText(effective_yaml, "effective config");
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }

  const std::string out_dir = options.out_dir.empty() ? app::DefaultOutDir() : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    return MakeError(ErrorCode::kInvalidArgument, "output folder " + out_dir + ": cannot create it");
  }
  link->paths_ = app::OutputPaths::In(out_dir);
  Result<std::unique_ptr<app::SessionLogWriter>> log = app::SessionLogWriter::Open(link->paths_.session_log, link->clock_);
  if (!log.ok()) return MakeError(ErrorCode::kInvalidArgument, "output folder " + out_dir + ": " + log.error().message);
  link->log_ = std::move(log).value();
  link->log_->WriteHeader({kProgram, options.robot, UtcNow()});
  link->log_->WriteConfig(config.session.seed, effective_yaml);

  note("connecting to " + options.robot);
  app::RobotLink::Opener opener;
  app::RobotLinkOptions link_options{config.connect_timeout, config.reconnect_for, config.robot};
  LiveLink* self = link.get();
  if (link->world_) {
    Result<std::unique_ptr<app::SimHost>> host =
        app::SimHost::Start(*link->world_, {config.session.seed, options.realtime_sim});
    if (!host.ok()) return host.error();
    link->sim_host_ = std::move(host).value();
    opener = [self](Duration) -> Result<std::unique_ptr<ByteStream>> {
      std::unique_ptr<ByteStream> stream = self->sim_host_->TakeServerStream();
      if (!stream) return MakeError(ErrorCode::kDisconnected, "the simulated robot's link is gone");
      return std::unique_ptr<ByteStream>(std::make_unique<ReportingStream>(std::move(stream), self->report_));
    };
    link_options.reconnect_for = Duration::zero();  // nothing to reconnect to in process
  } else {
    opener = [self, uri = *uri](Duration timeout) -> Result<std::unique_ptr<ByteStream>> {
      Result<std::unique_ptr<ByteStream>> stream = transport::Open(uri, timeout);
      if (!stream.ok()) return stream.error();
      return std::unique_ptr<ByteStream>(std::make_unique<ReportingStream>(std::move(stream).value(), self->report_));
    };
  }
  Result<std::unique_ptr<app::RobotLink>> linked =
      app::RobotLink::Connect(opener, link_options, *link->log_, link->clock_, cut_short, note);
  if (!linked.ok()) {
    link->log_->WriteEnd("failed", linked.error().ToString());
    return MakeError(linked.error().code,
                     "cannot reach the robot at " + options.robot + ": " + linked.error().ToString());
  }
  link->robot_ = std::move(linked).value();
  const protocol::HelloAck& ack = link->robot_->hello();
  if (!ack.capabilities.can_move) {
    link->log_->WriteEnd("failed", "the robot cannot move");
    return MakeError(ErrorCode::kUnsupported,
                     "the robot at " + options.robot + " says it cannot move (a bench rig): no session possible");
  }
  link->robot_name_ = ack.name;
  note("connected to " + ack.name + " at " + options.robot + "; writing to " + out_dir);
  return link;
}

LinkReport LiveLink::Report() const {
  return {true, robot_->state(), robot_->stats(), robot_->endpoint()};
}

void LiveLink::SetReporter(std::function<void()> report) { report_ = std::move(report); }

double LiveLink::RobotTimeS() const {
  if (sim_host_) return sim_host_->Truth().robot_time_s;
  return std::chrono::duration<double>(Clock::now() - session_start_).count();
}

app::SweepNote LiveLink::NoteForSweep(int index) const {
  app::SweepNote note;
  note.index = index;
  note.t_ns = log_->SinceStartNs(clock_.Now());
  if (sim_host_) {
    const app::SimTruth truth = sim_host_->Truth();
    note.robot_time_s = truth.robot_time_s;
    note.truth = truth.true_pose;
  } else {
    note.robot_time_s = RobotTimeS();
  }
  return note;
}

}  // namespace nxtmap::gui
