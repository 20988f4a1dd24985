#include "robot-client/app/command_loop.h"

#include <cmath>
#include <type_traits>
#include <utility>
#include <variant>

#include "protocol/codec.h"

namespace nxtmap::robot {
namespace {

using protocol::ErrorKind;
using protocol::Message;
using protocol::MessageType;

std::string Truncate(std::string text, std::size_t max) {
  if (text.size() > max) text.resize(max);
  return text;
}

}  // namespace

Status Validate(const RobotOptions& o) {
  auto bad = [](const std::string& what) { return MakeError(ErrorCode::kInvalidArgument, what); };
  if (o.name.empty() || o.name.size() > protocol::kMaxNameLength) {
    return bad("name: must be 1 to " + std::to_string(protocol::kMaxNameLength) + " bytes");
  }
  if (!(o.move.stop_distance_m >= 0.0) || !std::isfinite(o.move.stop_distance_m)) {
    return bad("stop distance: must be a finite distance >= 0 m");
  }
  if (o.move.blocked_pings < 1) return bad("blocked pings: must be at least 1");
  if (o.watchdog.count() <= 0) return bad("watchdog: must be positive");
  if (o.idle_wait.count() < 0) return bad("idle wait: must not be negative");
  if (o.motion_poll.count() < 0) return bad("motion poll: must not be negative");
  if (o.handshake_deadline.count() < 0) return bad("handshake deadline: must not be negative");
  if (o.keep_alive_interval.count() <= 0) return bad("keep-alive interval: must be positive");
  if (o.battery_interval.count() <= 0) return bad("battery interval: must be positive");
  if (o.capabilities.max_sweep_count < 1) return bad("max sweep count: must be at least 1");
  return Validate(o.sonar);
}

CommandLoop::CommandLoop(protocol::Connection& connection, RobotHardware hardware,
                         Clock& link_clock, RobotOptions options)
    : connection_(connection),
      drive_(hardware.drive),
      robot_clock_(hardware.clock),
      keep_alive_(hardware.keep_alive),
      clock_(link_clock),
      options_(std::move(options)),
      reader_(hardware.sensor, hardware.drive, options_.sonar),
      move_(hardware.drive, hardware.sensor, options_.move),
      sweep_(hardware.drive, reader_),
      last_heard_(link_clock.Now()),
      opened_at_(link_clock.Now()),
      last_keep_alive_(link_clock.Now()),
      set_busy_hook_(hardware.set_busy_hook),
      battery_mv_(hardware.battery_mv),
      brake_now_(hardware.brake_now) {
  NXTMAP_CHECK(Validate(options_).ok(), "CommandLoop needs validated RobotOptions");
  if (set_busy_hook_) set_busy_hook_([this] { ServeLinkWhileBusy(); });
}

CommandLoop::~CommandLoop() {
  // Whatever ends the loop, the robot does not drive on by itself.
  (void)AbortMotion(/*defer=*/true);
  if (set_busy_hook_) set_busy_hook_(nullptr);
}

void CommandLoop::NoteHeard() {
  if (connection_.stats().frames_received == frames_seen_) return;
  frames_seen_ = connection_.stats().frames_received;
  last_heard_ = clock_.Now();
  watchdog_tripped_ = false;
  defer_replies_ = false;
}

void CommandLoop::ServeLinkWhileBusy() {
  if (serving_link_ || !handshaken_ || busy_link_error_) return;
  serving_link_ = true;
  Result<std::optional<Message>> message = connection_.Receive(Duration::zero());
  if (!message) {
    busy_link_error_ = message.error();
  } else {
    NoteHeard();
    if (message->has_value() && protocol::TypeOf(**message) != MessageType::kHeartbeat) {
      inbox_.push_back(std::move(**message));
    }
  }
  // The period ran out inside this step (a filtered reading, a check of a move on a slow
  // link): brake now rather than when the step ends.
  const Duration silent = clock_.Now() - last_heard_;
  if (brake_now_ && busy() && !watchdog_tripped_ && !early_brake_ &&
      silent >= options_.watchdog) {
    const TimePoint since = last_heard_;
    if (brake_now_()) early_brake_ = EarlyBrake{silent, since, clock_.Now()};
  }
  serving_link_ = false;
}

int CommandLoop::executed(MessageType type) const {
  return executed_[static_cast<std::size_t>(type)];
}

protocol::HelloAck CommandLoop::MakeHelloAck() const {
  protocol::HelloAck ack;
  ack.name = options_.name;
  ack.capabilities = options_.capabilities;
  return ack;
}

Status CommandLoop::Run() {
  for (;;) {
    if (Status s = Step(); !s) return s;
  }
}

Status CommandLoop::Step() {
  Status status = handshaken_ ? Status::Ok() : TryHandshake();
  if (status && handshaken_) {
    // A command that came while the hardware was busy goes first; then the link, without
    // waiting while a motion runs.
    const Duration wait = busy() || !inbox_.empty() ? Duration::zero() : Duration(options_.idle_wait);
    Result<std::optional<Message>> message = connection_.Receive(wait);
    if (busy_link_error_) {
      message = *busy_link_error_;
      busy_link_error_.reset();
    }
    if (message && !inbox_.empty()) {
      if (message->has_value() && protocol::TypeOf(**message) != MessageType::kHeartbeat) {
        inbox_.push_back(std::move(**message));
      }
      message = std::optional<Message>(std::move(inbox_.front()));
      inbox_.pop_front();
    }
    if (!message) {
      status = message.error();
    } else {
      NoteHeard();
      if (!defer_replies_ && !deferred_replies_.empty()) {
        std::vector<Message> replies = std::move(deferred_replies_);
        deferred_replies_.clear();
        for (const Message& reply : replies) {
          if (status) status = Reply(reply);
        }
      }
      if (status) status = MaybeReportBattery();
      if (status && message->has_value()) status = Handle(**message);
      if (status) status = AdvanceMotion();
      if (status) status = CheckWatchdog();
      if (status && keep_alive_ &&
          clock_.Now() - last_keep_alive_ >= options_.keep_alive_interval) {
        last_keep_alive_ = clock_.Now();
        // A brick that stops answering shows up in the next motion or ping.
        (void)keep_alive_();
      }
    }
  }
  if (!status) {
    (void)AbortMotion(/*defer=*/true);
    (void)drive_.Stop();
  }
  return status;
}

Status CommandLoop::TryHandshake() {
  if (options_.handshake_deadline.count() > 0 &&
      clock_.Now() - opened_at_ >= options_.handshake_deadline) {
    return MakeError(ErrorCode::kTimeout,
                     "no HELLO within " + std::to_string(options_.handshake_deadline.count()) +
                         " ms of connecting; waiting for a new connection");
  }
  Result<protocol::Hello> hello =
      protocol::AcceptHandshake(connection_, MakeHelloAck(), options_.idle_wait);
  if (hello) {
    handshaken_ = true;
    server_minor_ = hello->minor;
    frames_seen_ = connection_.stats().frames_received;
    last_heard_ = clock_.Now();
    next_battery_report_ = clock_.Now();
    return Status::Ok();
  }
  // No Hello yet, or one of the wrong version (already refused with an Error): keep
  // waiting for the server's next Hello.
  const ErrorCode code = hello.error().code;
  if (code == ErrorCode::kTimeout || code == ErrorCode::kProtocol) return Status::Ok();
  return hello.error();
}

Status CommandLoop::CheckWatchdog() {
  const Duration silent = clock_.Now() - last_heard_;
  if (options_.give_up_after.count() > 0 && silent >= options_.give_up_after) {
    return MakeError(ErrorCode::kTimeout, "server silent for " +
                                              std::to_string(options_.give_up_after.count()) +
                                              " ms; waiting for a new connection");
  }
  if (early_brake_) {
    const EarlyBrake early = *early_brake_;
    early_brake_.reset();
    return TripWatchdog(early.silent, early.silent_since, early.braked_at);
  }
  if (watchdog_tripped_ || silent < options_.watchdog) return Status::Ok();
  return TripWatchdog(silent, last_heard_, std::nullopt);
}

Status CommandLoop::TripWatchdog(Duration silent, TimePoint silent_since,
                                 std::optional<TimePoint> braked_at) {
  // docs/protocol.md "Liveness": the robot-side safety watchdog.
  watchdog_tripped_ = true;
  // The brake first: ending the motion's bookkeeping (its result's pose) can wait.
  const TimePoint stopping = clock_.Now();
  if (Status s = drive_.Stop(); !s) return s;
  ++watchdog_stops_;
  last_watchdog_stop_ = WatchdogStop{silent, braked_at.value_or(stopping) - silent_since,
                                     clock_.Now() - silent_since};
  return AbortMotion(/*defer=*/true);
}

Status CommandLoop::Handle(const Message& message) {
  const MessageType type = protocol::TypeOf(message);
  switch (type) {
    case MessageType::kHeartbeat:
    case MessageType::kAck:
      return Status::Ok();
    case MessageType::kError:
      // The server reports a problem with something we sent; nothing to execute.
      return Status::Ok();
    default:
      break;
  }
  ++executed_[static_cast<std::size_t>(type)];
  return std::visit(
      [&](const auto& m) -> Status {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::Hello>) {
          return HandleHello(m);
        } else if constexpr (std::is_same_v<T, protocol::MoveTo>) {
          return HandleMoveTo(m);
        } else if constexpr (std::is_same_v<T, protocol::GetPose>) {
          return ReplyPose();
        } else if constexpr (std::is_same_v<T, protocol::SetPose>) {
          if (busy()) return ReplyError(ErrorKind::kBusy, "SET_POSE while moving");
          if (Status s = drive_.SetOdometryPose(m.pose); !s) {
            return ReplyError(ErrorKind::kHardware, s.error().message);
          }
          return ReplyPose();
        } else if constexpr (std::is_same_v<T, protocol::SweepRequest>) {
          return HandleSweep(m);
        } else if constexpr (std::is_same_v<T, protocol::ReadingRequest>) {
          if (busy()) return ReplyError(ErrorKind::kBusy, "READING_REQUEST while moving");
          Result<SonarReading> reading = reader_.Take();
          if (!reading) return ReplyError(ErrorKind::kHardware, reading.error().message);
          return Reply(protocol::Reading{ForServer(*reading)});
        } else if constexpr (std::is_same_v<T, protocol::Stop>) {
          return HandleStop();
        } else {
          return ReplyError(ErrorKind::kUnknownCommand,
                            std::string("not a command: ") + protocol::ToString(type));
        }
      },
      message);
}

Status CommandLoop::HandleHello(const protocol::Hello& hello) {
  // A new session on the same link (the server restarted its side): a motion in progress
  // belongs to the old one.
  if (Status s = AbortMotion(/*defer=*/false); !s) return s;
  if (hello.major != protocol::kProtocolMajor) {
    return ReplyError(ErrorKind::kVersionMismatch, "robot speaks " +
                                                       std::to_string(protocol::kProtocolMajor) +
                                                       ", server " + std::to_string(hello.major));
  }
  server_minor_ = hello.minor;
  return Reply(MakeHelloAck());
}

Status CommandLoop::HandleMoveTo(const protocol::MoveTo& move) {
  if (!options_.capabilities.can_move) {
    return ReplyError(ErrorKind::kNotSupported, "this robot cannot move");
  }
  if (busy()) return ReplyError(ErrorKind::kBusy, "MOVE_TO while moving");
  if (!std::isfinite(move.target.x) || !std::isfinite(move.target.y) ||
      !std::isfinite(move.target.theta)) {
    return ReplyError(ErrorKind::kBadArgument, "MOVE_TO target is not finite");
  }
  if (Status s = move_.Start(move.target); !s) {
    (void)drive_.Stop();
    return ReplyError(ErrorKind::kHardware, s.error().message);
  }
  // Already there, or blocked before moving at all.
  if (!move_.active()) return ReplyMove();
  return Status::Ok();
}

Status CommandLoop::HandleSweep(const protocol::SweepRequest& request) {
  if (!options_.capabilities.can_move) {
    return ReplyError(ErrorKind::kNotSupported, "this robot cannot turn to sweep");
  }
  if (busy()) return ReplyError(ErrorKind::kBusy, "SWEEP_REQUEST while moving");
  if (request.count < 0 || request.count > options_.capabilities.max_sweep_count) {
    return ReplyError(ErrorKind::kBadArgument,
                      "sweep count " + std::to_string(request.count) + " not in 0.." +
                          std::to_string(options_.capabilities.max_sweep_count));
  }
  if (!std::isfinite(request.step_rad)) {
    return ReplyError(ErrorKind::kBadArgument, "sweep step is not finite");
  }
  // README section 9: a sweep of 0 is answered by one frame with no readings.
  if (request.count == 0) return Reply(protocol::SweepReadings{0, 0, {}});
  if (Status s = sweep_.Start(request); !s) {
    return ReplyError(ErrorKind::kHardware, s.error().message);
  }
  if (!sweep_.active()) return ReplySweep();
  return Status::Ok();
}

Status CommandLoop::HandleStop() {
  if (Status s = AbortMotion(/*defer=*/false); !s) return s;
  if (Status s = drive_.Stop(); !s) return ReplyError(ErrorKind::kHardware, s.error().message);
  return ReplyPose();
}

Status CommandLoop::AdvanceMotion() {
  if (!busy()) return Status::Ok();
  robot_clock_.SleepFor(options_.motion_poll);
  if (move_.active()) {
    Result<bool> moving = move_.Step();
    if (!moving) return ReplyError(ErrorKind::kHardware, moving.error().message);
    if (!*moving) return ReplyMove();
  } else if (sweep_.active()) {
    Result<bool> sweeping = sweep_.Step();
    if (!sweeping) return ReplyError(ErrorKind::kHardware, sweeping.error().message);
    if (!*sweeping) return ReplySweep();
  }
  return Status::Ok();
}

Status CommandLoop::AbortMotion(bool defer) {
  const bool was_moving = move_.active(), was_sweeping = sweep_.active();
  if (!was_moving && !was_sweeping) return Status::Ok();
  defer_replies_ = defer_replies_ || defer;
  if (was_moving) {
    if (Status s = move_.Abort(); !s) return ReplyError(ErrorKind::kHardware, s.error().message);
    return ReplyMove();
  }
  if (Status s = sweep_.Abort(); !s) return ReplyError(ErrorKind::kHardware, s.error().message);
  // The readings taken so far, as a complete (shorter) sweep.
  return ReplySweep();
}

Status CommandLoop::ReplyMove() {
  NXTMAP_CHECK(move_.result().has_value(), "ReplyMove without a finished move");
  return Reply(*move_.result());
}

SonarReading CommandLoop::ForServer(SonarReading reading) const {
  if (server_minor_ < 1) reading.failed = false;  // range_m is nullopt: "no echo"
  return reading;
}

Status CommandLoop::MaybeReportBattery() {
  if (!battery_mv_ || server_minor_ < 1 || clock_.Now() < next_battery_report_) {
    return Status::Ok();
  }
  next_battery_report_ = clock_.Now() + options_.battery_interval;
  Result<int> mv = battery_mv_();
  // A battery that cannot be read now is read again next time; the link carries on.
  if (!mv) return Status::Ok();
  return Reply(protocol::BatteryReport{*mv});
}

Status CommandLoop::ReplySweep() {
  std::vector<SonarReading> readings;
  for (const SonarReading& r : sweep_.readings()) readings.push_back(ForServer(r));
  for (const protocol::SweepReadings& frame : protocol::SplitSweep(readings)) {
    if (Status s = Reply(frame); !s) return s;
  }
  return Status::Ok();
}

Status CommandLoop::ReplyPose() {
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return ReplyError(ErrorKind::kHardware, pose.error().message);
  return Reply(protocol::PoseReport{*pose});
}

Status CommandLoop::ReplyError(ErrorKind kind, std::string text) {
  return Reply(
      protocol::ErrorMessage{kind, Truncate(std::move(text), protocol::kMaxErrorTextLength)});
}

Status CommandLoop::Reply(const Message& message) {
  if (defer_replies_) {
    deferred_replies_.push_back(message);
    return Status::Ok();
  }
  Status sent = connection_.Send(message);
  // A reply the server never acknowledged is given up (the server will ask again); only a
  // link that is gone ends the loop.
  if (!sent && sent.error().code == ErrorCode::kDisconnected) return sent;
  return Status::Ok();
}

}  // namespace nxtmap::robot
