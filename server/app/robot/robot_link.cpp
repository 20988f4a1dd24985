#include "server/app/robot/robot_link.h"

#include <cstdio>

namespace nxtmap::app {
namespace {

constexpr const char* kServerName = "nxtmap-server";
// Pause between two attempts to open the endpoint again.
constexpr Duration kReopenPause = std::chrono::seconds(1);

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
      info_(std::move(info)) {}

Result<std::unique_ptr<RobotLink>> RobotLink::Connect(Opener open, RobotLinkOptions options,
                                                      SessionLogWriter& log, Clock& clock,
                                                      const std::atomic<bool>* stop, Info info) {
  std::unique_ptr<RobotLink> link(
      new RobotLink(std::move(open), options, log, clock, stop, std::move(info)));
  if (Status s = link->Open(); !s.ok()) return s.error();
  return link;
}

void RobotLink::NoteStatus(const protocol::Message& message) {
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

Status RobotLink::Open() {
  if (connection_) last_stats_ = connection_->stats();
  robot_.reset();
  connection_.reset();
  if (stream_) stream_->Close();
  Result<std::unique_ptr<ByteStream>> stream = open_(options_.connect_timeout);
  if (!stream.ok()) return stream.error();
  stream_ = std::move(stream).value();
  connection_ = std::make_unique<protocol::Connection>(*stream_, clock_);
  connection_->SetFrameTap(log_.Tap());
  connection_->SetStatusHandler([this](const protocol::Message& m) { NoteStatus(m); });
  log_.WriteConnect(stream_->Describe());
  protocol::Hello hello;
  hello.name = kServerName;
  Result<protocol::HelloAck> ack =
      protocol::Handshake(*connection_, hello, options_.connect_timeout);
  if (!ack.ok()) return MakeError(ack.error().code, "no handshake: " + ack.error().ToString());
  hello_ = *ack;
  robot_ = std::make_unique<ProtocolRobot>(*connection_, options_.robot, stop_);
  return {};
}

template <typename R, typename F>
R RobotLink::WithReconnect(F call) {
  R result = call(*robot_);
  const Error* error = ErrorOf(result);
  if (error == nullptr || !LinkIsGone(*error) || options_.reconnect_for <= Duration::zero()) {
    return result;
  }
  const TimePoint deadline = clock_.Now() + options_.reconnect_for;
  if (info_) info_("link lost (" + error->ToString() + "); reconnecting...");
  while (clock_.Now() < deadline && !(stop_ != nullptr && stop_->load())) {
    if (Status s = Open(); s.ok()) {
      ++reconnects_;
      if (info_) info_("reconnected to " + stream_->Describe() + "; sending the command again");
      return call(*robot_);  // once: a link that drops again fails the command
    }
    clock_.SleepFor(kReopenPause);
  }
  if (robot_ == nullptr) {  // the last attempt failed half way: keep a usable (dead) link
    return MakeError(error->code, error->message + "; no new link within the reconnect time");
  }
  return result;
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
