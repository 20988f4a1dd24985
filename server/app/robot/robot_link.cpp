#include "server/app/robot/robot_link.h"

#include "protocol/schema.h"

#include <algorithm>
#include <cstdio>
#include <random>

namespace nxtmap::app {
namespace {

constexpr const char* kServerName = "nxtmap-server";
// The pauses between attempts to open the endpoint again: none before the first (a cut
// link is usually back at once), then doubling up to the last.
constexpr Duration kFirstReopenPause = std::chrono::milliseconds(50);
constexpr Duration kLastReopenPause = std::chrono::seconds(2);

// Not a draw of the session's seeded generator: the id names this run to the robot and
// must differ between two runs of the same seed, or the robot would take the second for a
// reconnect of the first.
std::uint32_t FreshSessionId() {
  std::random_device device;
  std::uint32_t id = 0;
  while (id == 0) id = device();
  return id;
}

std::uint64_t FreshNonce() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) | device();
}


bool LinkIsGone(const Error& e) {
  return e.code == ErrorCode::kDisconnected || e.code == ErrorCode::kTimeout ||
         e.code == ErrorCode::kIo;
}

const Error* ErrorOf(const Status& s) { return s.ok() ? nullptr : &s.error(); }
template <typename T>
const Error* ErrorOf(const Result<T>& r) {
  return r.ok() ? nullptr : &r.error();
}

}  // namespace

RobotLink::RobotLink(Opener open, RobotLinkOptions options, SessionLogWriter& log, Clock& clock,
                     const std::atomic<bool>* stop, Info info)
    : open_(std::move(open)),
      options_(options),
      log_(log),
      clock_(clock),
      stop_(stop),
      info_(std::move(info)),
      session_id_(FreshSessionId()) {}

protocol::LinkStats RobotLink::stats() const {
  protocol::LinkStats sum = past_stats_;
  if (connection_) sum += connection_->stats();
  return sum;
}

Result<std::unique_ptr<RobotLink>> RobotLink::Connect(Opener open, RobotLinkOptions options,
                                                      SessionLogWriter& log, Clock& clock,
                                                      const std::atomic<bool>* stop, Info info) {
  std::unique_ptr<RobotLink> link(
      new RobotLink(std::move(open), options, log, clock, stop, std::move(info)));
  // The robot may close a link whose handshake has not succeeded in its few seconds (a
  // HELLO lost again and again on a noisy line): the link is opened again, until the
  // connect time runs out or the robot answers with a refusal.
  const TimePoint deadline = clock.Now() + options.connect_timeout;
  Duration pause = Duration::zero();
  for (;;) {
    Status opened = link->Open(deadline - clock.Now());
    if (opened.ok()) break;
    if (!LinkIsGone(opened.error()) || clock.Now() + pause >= deadline ||
        (stop != nullptr && stop->load())) {
      return opened.error();
    }
    clock.SleepFor(pause);
    pause = std::clamp(2 * pause, kFirstReopenPause, kLastReopenPause);
  }
  return link;
}

void RobotLink::NoteStatus(const protocol::Message& message) {
  if (const auto* tacho = std::get_if<protocol::TachoReport>(&message)) {
    tacho_ = *tacho;
    return;
  }
  const auto* battery = std::get_if<protocol::BatteryReport>(&message);
  if (battery == nullptr) return;
  battery_v_ = battery->millivolts / 1000.0;
  if (!info_) return;
  char text[96];
  if (*battery_v_ < kLowBatteryV) {
    std::snprintf(text, sizeof text, "warning: the robot's battery is low: %.2f V (under %.1f V)",
                  *battery_v_, kLowBatteryV);
  } else {
    std::snprintf(text, sizeof text, "robot battery %.2f V", *battery_v_);
  }
  info_(text);
}

Status RobotLink::Open(Duration timeout) {
  // The old stream and connection stay (closed) until a new stream replaces them, so the
  // robot never refers to a connection that is gone.
  if (stream_) stream_->Close();
  const TimePoint opening = clock_.Now();
  Result<std::unique_ptr<ByteStream>> stream = open_(timeout);
  if (!stream.ok()) return stream.error();
  protocol::ConnectionOptions connection_options;
  if (connection_) {
    past_stats_ += connection_->stats();
    connection_options.initial_rto = protocol::InitialRtoAfter(connection_->stats(), connection_options);
  }
  auto old_stream = std::move(stream_);
  auto old_connection = std::move(connection_);
  stream_ = std::move(stream).value();
  connection_ = std::make_unique<protocol::Connection>(*stream_, clock_, connection_options);
  if (robot_) robot_->Rebind(*connection_);
  old_connection.reset();
  old_stream.reset();
  if (logging_) connection_->SetFrameTap(log_.Tap());
  connection_->SetStatusHandler([this](const protocol::Message& m) { NoteStatus(m); });
  connection_->SetStateHandler([this](protocol::LinkState s) {
    if (options_.on_change) options_.on_change({LinkChange::Kind::kState, {}, s});
  });
  log_.WriteConnect(stream_->Describe());
  protocol::Hello hello;
  hello.name = kServerName;
  hello.session_id = session_id_;
  hello.nonce = FreshNonce();
  if (options_.token) hello.proof = protocol::HelloProof(*options_.token, hello.nonce, session_id_);
  Result<protocol::HelloAck> ack =
      protocol::Handshake(*connection_, hello, std::max(timeout - (clock_.Now() - opening), Duration::zero()));
  if (!ack.ok()) return MakeError(ack.error().code, "no handshake: " + ack.error().ToString());
  if (options_.token &&
      ack->proof != protocol::AckProof(*options_.token, hello.nonce, session_id_)) {
    return MakeError(ErrorCode::kProtocol,
                     "no handshake: robot '" + ack->name + "' did not prove the shared token "
                     "(--token-file): " + (ack->proof == 0 ? "it has none" : "it has another"));
  }
  if (ack->schema_hash != protocol::kSchemaHash && info_) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "warning: robot '%s' speaks %d.%d with another message set (schema hash "
                  "%08x, this server's %08x): replies may be misread",
                  ack->name.c_str(), ack->major, ack->minor, ack->schema_hash, protocol::kSchemaHash);
    info_(text);
  }
  const bool reconnect = robot_ != nullptr;
  if (reconnect && !ack->resumed && info_) {
    info_("warning: the robot did not keep this session (was it restarted?): the command "
          "runs afresh");
  }
  hello_ = *ack;
  if (!robot_) robot_ = std::make_unique<ProtocolRobot>(*connection_, options_.robot, stop_);
  return {};
}

void RobotLink::SetLogging(bool on) {
  logging_ = on;
  if (connection_) connection_->SetFrameTap(on ? log_.Tap() : protocol::Connection::FrameTap{});
}

template <typename R, typename F>
R RobotLink::WithReconnect(F call) {
  R result = call(*robot_);
  for (;;) {
    const Error* error = ErrorOf(result);
    if (error == nullptr || !LinkIsGone(*error) || options_.reconnect_for <= Duration::zero()) {
      return result;
    }
    const TimePoint deadline = clock_.Now() + options_.reconnect_for;
    if (info_) info_("link lost (" + error->ToString() + "); reconnecting...");
    const auto tell = [this](LinkChange::Kind kind, Duration left) {
      if (options_.on_change) options_.on_change({kind, left});
    };
    Duration pause = Duration::zero();
    Status opened = MakeError(ErrorCode::kCancelled, "stopped on request");
    while (clock_.Now() < deadline && !(stop_ != nullptr && stop_->load())) {
      tell(LinkChange::Kind::kReconnecting, deadline - clock_.Now());
      opened = Open(options_.connect_timeout);
      if (opened.ok()) break;
      clock_.SleepFor(std::min(pause, deadline - clock_.Now()));
      pause = std::clamp(2 * pause, kFirstReopenPause, kLastReopenPause);
    }
    if (!opened.ok()) {
      tell(LinkChange::Kind::kLostForGood, Duration::zero());
      return MakeError(error->code, error->message + "; no new link within " +
                                        std::to_string(ToSeconds(options_.reconnect_for)) +
                                        " s (last attempt: " + opened.error().ToString() + ")");
    }
    ++reconnects_;
    tell(LinkChange::Kind::kReconnected, Duration::zero());
    if (info_) {
      info_("reconnected to " + stream_->Describe() + " (session " +
            std::to_string(session_id_) + (hello_.resumed ? ", resumed" : ", not kept") +
            "); asking for command " + std::to_string(robot_->last_command()) + " again");
    }
    robot_->RepeatLastCommand();
    result = call(*robot_);
  }
}

Result<RobotMoveResult> RobotLink::MoveTo(const Pose2& target) {
  return WithReconnect<Result<RobotMoveResult>>([&](ProtocolRobot& r) { return r.MoveTo(target); });
}

Result<Pose2> RobotLink::GetPose() {
  return WithReconnect<Result<Pose2>>([&](ProtocolRobot& r) { return r.GetPose(); });
}

Status RobotLink::SetPose(const Pose2& pose) {
  return WithReconnect<Status>([&](ProtocolRobot& r) { return r.SetPose(pose); });
}

Result<std::vector<SonarReading>> RobotLink::Sweep(const SweepSpec& spec) {
  return WithReconnect<Result<std::vector<SonarReading>>>(
      [&](ProtocolRobot& r) { return r.Sweep(spec); });
}

Status RobotLink::Poll() {
  if (connection_ == nullptr) return MakeError(ErrorCode::kDisconnected, "no link");
  return connection_->Poll();
}

Result<Pose2> RobotLink::Stop() {
  if (robot_ == nullptr) return MakeError(ErrorCode::kDisconnected, "STOP: no link");
  return robot_->Stop();
}

}  // namespace nxtmap::app
