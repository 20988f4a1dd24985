#include "robot-client/app/command_loop.h"

#include <cmath>
#include <type_traits>
#include <utility>
#include <variant>

#include "protocol/codec.h"
#include "robot-client/app/status_report.h"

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

CommandLoop::CommandLoop(protocol::Connection* connection, RobotHardware hardware,
                         Clock& link_clock, RobotOptions options)
    : connection_(connection),
      drive_(hardware.drive),
      robot_clock_(hardware.clock),
      keep_alive_(hardware.keep_alive),
      clock_(link_clock),
      options_(std::move(options)),
      reader_(hardware.sensor, hardware.drive, options_.sonar, &hardware.clock),
      move_(hardware.drive, hardware.sensor, options_.move),
      sweep_(hardware.drive, reader_),
      tacho_(hardware.drive),
      opened_at_(link_clock.Now()),
      last_heard_(link_clock.Now()),
      last_keep_alive_(link_clock.Now()),
      set_busy_hook_(hardware.set_busy_hook),
      battery_mv_(hardware.battery_mv),
      brake_now_(hardware.brake_now) {
  NXTMAP_CHECK(Validate(options_).ok(), "CommandLoop needs validated RobotOptions");
  if (set_busy_hook_) set_busy_hook_([this] { ServeLinkWhileBusy(); });
}

CommandLoop::~CommandLoop() {
  // Whatever ends the loop, the robot does not drive on by itself.
  connection_ = nullptr;
  (void)EndMotion(Ending::kSessionOver);
  (void)drive_.Stop();
  if (set_busy_hook_) set_busy_hook_(nullptr);
}

void CommandLoop::Attach(protocol::Connection& connection, std::optional<protocol::Hello> hello) {
  connection_ = &connection;
  handshaken_ = false;
  pending_hello_ = std::move(hello);
  frames_seen_ = connection.stats().frames_received;
  opened_at_ = clock_.Now();
  inbox_.clear();
  busy_link_error_.reset();
}

void CommandLoop::Detach() {
  connection_ = nullptr;
  handshaken_ = false;
  pending_hello_.reset();
  inbox_.clear();
  busy_link_error_.reset();
}

void CommandLoop::NoteHeard() {
  if (connection_ == nullptr || connection_->stats().frames_received == frames_seen_) return;
  frames_seen_ = connection_->stats().frames_received;
  if (!handshaken_) return;  // a stranger's frames do not keep a session's robot moving
  last_heard_ = clock_.Now();
  watchdog_tripped_ = false;
}

void CommandLoop::ServeLinkWhileBusy() {
  if (serving_link_ || !handshaken_ || busy_link_error_ || connection_ == nullptr) return;
  serving_link_ = true;
  Result<std::optional<Message>> message = connection_->Receive(Duration::zero());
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

void CommandLoop::KeepMoving() {
  if (keeping_moving_) return;
  keeping_moving_ = true;
  NoteHeard();
  // Errors end the motion with their own reply (queued); the send goes on.
  (void)AdvanceMotion();
  (void)CheckWatchdog();
  if (wait_hook_) wait_hook_();
  keeping_moving_ = false;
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

bool CommandLoop::Accepts(const protocol::Hello& hello) const {
  return !options_.check_hello || !options_.check_hello(hello).has_value();
}

protocol::Message CommandLoop::AnswerHello(const protocol::Hello& hello) {
  // The answer and all that follows are encoded for this server's minor. AcceptHandshake
  // sets it too, but a takeover's HELLO (read by the host) and a HELLO on a link already
  // handshaken (a restarted server) come past it, on a link set for this side's minor.
  if (connection_ != nullptr) connection_->set_peer_minor(hello.minor);
  if (options_.check_hello) {
    if (std::optional<protocol::ErrorMessage> refusal = options_.check_hello(hello)) {
      return *refusal;
    }
  }
  protocol::HelloAck ack = MakeHelloAck();
  ack.session_id = hello.session_id;
  if (options_.ack_proof) ack.proof = options_.ack_proof(hello);
  if (hello.session_id != 0 && hello.session_id == session_id_) {
    ack.resumed = true;  // the same session over a new link: everything is kept
  } else {
    // A new session: what ran belongs to the old one, and so do its replies.
    (void)EndMotion(Ending::kSessionOver);
    recent_.clear();
    outbox_.clear();
    session_id_ = hello.session_id;
  }
  return ack;
}

Status CommandLoop::Run() {
  for (;;) {
    if (Status s = Step(); !s) return s;
  }
}

Status CommandLoop::StepDetached() {
  Status status = AdvanceMotion();
  if (status) status = CheckWatchdog();
  return status;
}

Status CommandLoop::Step() {
  if (connection_ == nullptr) return MakeError(ErrorCode::kDisconnected, "no connection");
  Status status = handshaken_ ? Status::Ok() : TryHandshake();
  if (!status || !handshaken_) {
    // Waiting for a Hello: the motion of a session goes on meanwhile.
    if (status) status = StepDetached();
    return status;
  }
  // A command that came while the hardware was busy goes first; then the link, without
  // waiting while a motion runs.
  const Duration wait = busy() || !inbox_.empty() ? Duration::zero() : Duration(options_.idle_wait);
  Result<std::optional<Message>> message = connection_->Receive(wait);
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
  if (!message) return message.error();
  NoteHeard();
  status = Flush();  // replies held back while the server was silent
  if (status) status = MaybeReportBattery();
  if (status && message->has_value()) status = Handle(**message);
  if (status) status = AdvanceMotion();
  if (status) status = CheckWatchdog();
  if (status) status = Flush();
  // After the replies: the wheels' counts once a motion has ended (not into a silence).
  if (status && !watchdog_tripped_) status = tacho_.MaybeSend(*connection_);
  if (status) {
    const Duration silent = clock_.Now() - last_heard_;
    if (options_.give_up_after.count() > 0 && silent >= options_.give_up_after) {
      status = MakeError(ErrorCode::kTimeout,
                         "server silent for " + std::to_string(options_.give_up_after.count()) +
                             " ms; waiting for a new connection");
    }
  }
  if (status && keep_alive_ && clock_.Now() - last_keep_alive_ >= options_.keep_alive_interval) {
    last_keep_alive_ = clock_.Now();
    // A brick that stops answering shows up in the next motion or ping.
    (void)keep_alive_();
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
  Result<protocol::Hello> hello = MakeError(ErrorCode::kTimeout, "no HELLO yet");
  if (pending_hello_) {
    const protocol::Hello taken = *pending_hello_;
    pending_hello_.reset();
    const Message answer = AnswerHello(taken);
    if (Status s = connection_->SendReliable(answer); !s) return s;
    hello = taken;
  } else {
    hello = protocol::AcceptHandshake(
        *connection_, [this](const protocol::Hello& h) { return AnswerHello(h); },
        options_.idle_wait);
  }
  if (hello) {
    handshaken_ = true;
    frames_seen_ = connection_->stats().frames_received;
    last_heard_ = clock_.Now();
    watchdog_tripped_ = false;
    next_battery_report_ = clock_.Now();
    tacho_.Due();
    // README "Sessions and reconnects": what was not acknowledged goes again, first.
    return Flush();
  }
  // No Hello yet, or one of the wrong version (already refused with an Error): keep
  // waiting for the server's next Hello. A Hello this robot refused ends the connection.
  const ErrorCode code = hello.error().code;
  if (code == ErrorCode::kTimeout || code == ErrorCode::kProtocol) return Status::Ok();
  return hello.error();
}

Status CommandLoop::CheckWatchdog() {
  Duration silent = clock_.Now() - last_heard_;
  if (!watchdog_tripped_ && !early_brake_ && silent >= options_.watchdog && connection_ != nullptr &&
      handshaken_ && !serving_link_) {
    // A long hardware step (an NXT brake and settle over a slow Bluetooth link) may have
    // left the server's frames unread: silence is what the link has not brought, not what
    // this loop has not read. Read what is there first (it stays queued for the next Step).
    (void)connection_->Poll();
    NoteHeard();
    silent = clock_.Now() - last_heard_;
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
  // Nothing moves: nothing to stop (on the NXT a brake would only disturb the pose the
  // server just set).
  if (!busy() && !braked_at) return Status::Ok();
  // The brake first: ending the motion's bookkeeping (its result's pose) can wait.
  const TimePoint stopping = clock_.Now();
  if (Status s = drive_.Stop(); !s) return s;
  ++watchdog_stops_;
  last_watchdog_stop_ = WatchdogStop{silent, braked_at.value_or(stopping) - silent_since,
                                     clock_.Now() - silent_since};
  return EndMotion(Ending::kWatchdog);
}

CommandLoop::CommandRecord* CommandLoop::FindRecord(protocol::CommandId id) {
  for (CommandRecord& r : recent_) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

Status CommandLoop::Handle(const Message& message) {
  const MessageType type = protocol::TypeOf(message);
  switch (type) {
    case MessageType::kHeartbeat:
    case MessageType::kAck:
    case MessageType::kError:
      // An ERROR reports a problem with something we sent; nothing to execute.
      return Status::Ok();
    case MessageType::kHello:
      ++executed_[static_cast<std::size_t>(type)];
      return HandleHello(std::get<protocol::Hello>(message));
    default:
      break;
  }
  const protocol::CommandId id = protocol::CommandOf(message);
  if (protocol::IsCommand(type) && id != 0) {
    if (CommandRecord* known = FindRecord(id); known != nullptr && known->type == type) {
      // Sent again under the same number (the server lost our reply with its link): never
      // executed twice. A finished command's reply goes again; a running one's follows.
      ++repeats_;
      if (known->done) {
        for (const Message& reply : known->replies) outbox_.push_back(reply);
      }
      return Status::Ok();
    }
    // Remembered until a few newer commands have come (a server waits for each reply).
    constexpr std::size_t kRemembered = 8;
    recent_.push_back(CommandRecord{id, type, false, {}});
    if (recent_.size() > kRemembered) recent_.pop_front();
  }
  ++executed_[static_cast<std::size_t>(type)];
  return Execute(message);
}

Status CommandLoop::Execute(const Message& message) {
  const MessageType type = protocol::TypeOf(message);
  const protocol::CommandId id = protocol::CommandOf(message);
  return std::visit(
      [&](const auto& m) -> Status {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::MoveTo>) {
          return HandleMoveTo(m);
        } else if constexpr (std::is_same_v<T, protocol::GetPose>) {
          return ReplyPose(id);
        } else if constexpr (std::is_same_v<T, protocol::SetPose>) {
          if (busy()) return ReplyError(id, ErrorKind::kBusy, "SET_POSE while moving");
          if (Status s = drive_.SetOdometryPose(m.pose); !s) {
            return ReplyError(id, ErrorKind::kHardware, s.error().message);
          }
          return ReplyPose(id);
        } else if constexpr (std::is_same_v<T, protocol::SweepRequest>) {
          return HandleSweep(m);
        } else if constexpr (std::is_same_v<T, protocol::ReadingRequest>) {
          if (busy()) return ReplyError(id, ErrorKind::kBusy, "READING_REQUEST while moving");
          Result<SonarReading> reading = reader_.Take();
          if (!reading) return ReplyError(id, ErrorKind::kHardware, reading.error().message);
          protocol::Reading reply{*reading};
          reply.command = id;
          return Reply(reply);
        } else if constexpr (std::is_same_v<T, protocol::Stop>) {
          return HandleStop(id);
        } else {
          return ReplyError(id, ErrorKind::kUnknownCommand,
                            std::string("not a command: ") + protocol::ToString(type));
        }
      },
      message);
}

Status CommandLoop::HandleHello(const protocol::Hello& hello) {
  // A Hello on a link already handshaken: the server restarted its side (a new session,
  // unless it carries this one's id).
  if (hello.major != protocol::kProtocolMajor) {
    return ReplyError(0, ErrorKind::kVersionMismatch,
                      "robot speaks " + std::to_string(protocol::kProtocolMajor) + ", server " +
                          std::to_string(hello.major));
  }
  const Message answer = AnswerHello(hello);
  if (connection_ == nullptr) return Status::Ok();
  const Status sent = connection_->SendReliable(answer);
  if (!sent && sent.error().code == ErrorCode::kDisconnected) return sent;
  if (std::holds_alternative<protocol::ErrorMessage>(answer)) {
    return MakeError(ErrorCode::kDevice, "refused a HELLO: " +
                                             std::get<protocol::ErrorMessage>(answer).text);
  }
  return Flush();
}

Status CommandLoop::HandleMoveTo(const protocol::MoveTo& move) {
  const protocol::CommandId id = move.command;
  if (!options_.capabilities.can_move) {
    return ReplyError(id, ErrorKind::kNotSupported, "this robot cannot move");
  }
  if (busy()) return ReplyError(id, ErrorKind::kBusy, "MOVE_TO while moving");
  if (!std::isfinite(move.target.x) || !std::isfinite(move.target.y) ||
      !std::isfinite(move.target.theta)) {
    return ReplyError(id, ErrorKind::kBadArgument, "MOVE_TO target is not finite");
  }
  motion_command_ = id;
  if (Status s = move_.Start(move.target); !s) {
    (void)drive_.Stop();
    return ReplyError(id, ErrorKind::kHardware, s.error().message);
  }
  // Already there, or blocked before moving at all.
  if (!move_.active()) return ReplyMove();
  return Status::Ok();
}

Status CommandLoop::HandleSweep(const protocol::SweepRequest& request) {
  const protocol::CommandId id = request.command;
  if (!options_.capabilities.can_move) {
    return ReplyError(id, ErrorKind::kNotSupported, "this robot cannot turn to sweep");
  }
  if (busy()) return ReplyError(id, ErrorKind::kBusy, "SWEEP_REQUEST while moving");
  if (request.count < 0 || request.count > options_.capabilities.max_sweep_count) {
    return ReplyError(id, ErrorKind::kBadArgument,
                      "sweep count " + std::to_string(request.count) + " not in 0.." +
                          std::to_string(options_.capabilities.max_sweep_count));
  }
  if (!std::isfinite(request.step_rad)) {
    return ReplyError(id, ErrorKind::kBadArgument, "sweep step is not finite");
  }
  motion_command_ = id;
  // README "Session flow": a sweep of 0 is answered by one frame with no readings.
  if (request.count == 0) return Reply(protocol::SweepReadings{0, 0, {}, id});
  if (Status s = sweep_.Start(request); !s) {
    return ReplyError(id, ErrorKind::kHardware, s.error().message);
  }
  if (!sweep_.active()) return ReplySweep();
  return Status::Ok();
}

Status CommandLoop::HandleStop(protocol::CommandId id) {
  // The interrupted command's reply first, then STOP's (README "Session flow").
  if (Status s = EndMotion(Ending::kStop); !s) return s;
  if (Status s = drive_.Stop(); !s) return ReplyError(id, ErrorKind::kHardware, s.error().message);
  return ReplyPose(id);
}

Status CommandLoop::AdvanceMotion() {
  if (!busy()) return Status::Ok();
  robot_clock_.SleepFor(options_.motion_poll);
  if (move_.active()) {
    Result<bool> moving = move_.Step();
    if (!moving) return ReplyError(motion_command_, ErrorKind::kHardware, moving.error().message);
    if (!*moving) return ReplyMove();
  } else if (sweep_.active()) {
    Result<bool> sweeping = sweep_.Step();
    if (!sweeping) {
      return ReplyError(motion_command_, ErrorKind::kHardware, sweeping.error().message);
    }
    if (!*sweeping) return ReplySweep();
  }
  return Status::Ok();
}

Status CommandLoop::EndMotion(Ending ending) {
  const bool was_moving = move_.active(), was_sweeping = sweep_.active();
  if (!was_moving && !was_sweeping) return Status::Ok();
  const protocol::CommandId id = motion_command_;
  if (was_moving) {
    if (Status s = move_.Abort(); !s) {
      return ending == Ending::kSessionOver
                 ? s
                 : ReplyError(id, ErrorKind::kHardware, s.error().message);
    }
  } else if (Status s = sweep_.Abort(); !s) {
    return ending == Ending::kSessionOver ? s
                                          : ReplyError(id, ErrorKind::kHardware, s.error().message);
  }
  if (ending == Ending::kSessionOver) return Status::Ok();  // nobody is left to tell
  if (was_sweeping) return ReplySweep();  // the readings taken so far: total < count
  protocol::MoveResult result = *move_.result();
  result.outcome = ending == Ending::kStop ? protocol::MoveOutcome::kStopped
                                           : protocol::MoveOutcome::kWatchdog;
  result.command = id;
  tacho_.Due();
  return Reply(result);
}

Status CommandLoop::ReplyMove() {
  NXTMAP_CHECK(move_.result().has_value(), "ReplyMove without a finished move");
  protocol::MoveResult result = *move_.result();
  result.command = motion_command_;
  tacho_.Due();
  return Reply(result);
}

Status CommandLoop::MaybeReportBattery() {
  if (!battery_mv_ || clock_.Now() < next_battery_report_ || connection_ == nullptr) {
    return Status::Ok();
  }
  next_battery_report_ = clock_.Now() + options_.battery_interval;
  Result<int> mv = battery_mv_();
  // A battery that cannot be read now is read again next time; the link carries on.
  if (!mv) return Status::Ok();
  const Result<bool> sent = SendStatusReport(*connection_, protocol::BatteryReport{*mv});
  return sent ? Status::Ok() : Status(sent.error());
}

Status CommandLoop::ReplySweep() {
  // Every frame is queued (and remembered) before the first is sent: a link that drops in
  // the middle must not lose the rest.
  for (const protocol::SweepReadings& frame : protocol::SplitSweep(sweep_.readings())) {
    Queue(protocol::WithCommand(frame, motion_command_));
  }
  tacho_.Due();
  return Flush();
}

Status CommandLoop::ReplyPose(protocol::CommandId id) {
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return ReplyError(id, ErrorKind::kHardware, pose.error().message);
  protocol::PoseReport report{*pose};
  report.command = id;
  return Reply(report);
}

Status CommandLoop::ReplyError(protocol::CommandId id, ErrorKind kind, std::string text) {
  protocol::ErrorMessage error{kind, Truncate(std::move(text), protocol::kMaxErrorTextLength)};
  error.command = id;
  return Reply(error);
}

void CommandLoop::Queue(const Message& message) {
  if (CommandRecord* record = FindRecord(protocol::CommandOf(message)); record != nullptr) {
    record->replies.push_back(message);
    record->done = true;
  }
  outbox_.push_back(message);
}

Status CommandLoop::Reply(const Message& message) {
  Queue(message);
  return Flush();
}

Status CommandLoop::Flush() {
  // One reply in flight at a time (stop-and-wait); a reply queued while one is sent goes
  // after it. Nothing goes to a silent server: it goes when the server is heard again.
  if (flushing_ || connection_ == nullptr || !handshaken_ || watchdog_tripped_) {
    return Status::Ok();
  }
  flushing_ = true;
  Status status;
  protocol::SendOptions send;
  send.while_waiting = [this] { KeepMoving(); };
  while (!outbox_.empty() && status) {
    const Message next = outbox_.front();
    status = connection_->SendReliable(next, send);
    // Sent and acknowledged: it is the server's now. Otherwise the link is over, and the
    // reply stays queued for the next connection of this session.
    if (status) outbox_.pop_front();
  }
  flushing_ = false;
  return status;
}

}  // namespace nxtmap::robot
