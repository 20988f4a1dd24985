#include "protocol/messages.h"

#include <type_traits>

namespace nxtmap::protocol {

const char* ToString(MessageType type) {
  switch (type) {
    case MessageType::kHello: return "HELLO";
    case MessageType::kHelloAck: return "HELLO_ACK";
    case MessageType::kHeartbeat: return "HEARTBEAT";
    case MessageType::kAck: return "ACK";
    case MessageType::kError: return "ERROR";
    case MessageType::kMoveTo: return "MOVE_TO";
    case MessageType::kMoveResult: return "MOVE_RESULT";
    case MessageType::kGetPose: return "GET_POSE";
    case MessageType::kPoseReport: return "POSE_REPORT";
    case MessageType::kSetPose: return "SET_POSE";
    case MessageType::kSweepRequest: return "SWEEP_REQUEST";
    case MessageType::kSweepReadings: return "SWEEP_READINGS";
    case MessageType::kReadingRequest: return "READING_REQUEST";
    case MessageType::kReading: return "READING";
    case MessageType::kStop: return "STOP";
    case MessageType::kBatteryReport: return "BATTERY_REPORT";
    case MessageType::kTachoReport: return "TACHO_REPORT";
  }
  return "UNKNOWN";
}

const char* ToString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kVersionMismatch: return "version mismatch";
    case ErrorKind::kUnknownCommand: return "unknown command";
    case ErrorKind::kBadArgument: return "bad argument";
    case ErrorKind::kHardware: return "hardware";
    case ErrorKind::kBusy: return "busy";
    case ErrorKind::kNotSupported: return "not supported";
    case ErrorKind::kNotAuthorised: return "not authorised";
  }
  return "unknown error kind";
}

std::optional<MessageType> ToMessageType(std::uint8_t id) {
  switch (static_cast<MessageType>(id)) {
    case MessageType::kHello:
    case MessageType::kHelloAck:
    case MessageType::kHeartbeat:
    case MessageType::kAck:
    case MessageType::kError:
    case MessageType::kMoveTo:
    case MessageType::kMoveResult:
    case MessageType::kGetPose:
    case MessageType::kPoseReport:
    case MessageType::kSetPose:
    case MessageType::kSweepRequest:
    case MessageType::kSweepReadings:
    case MessageType::kReadingRequest:
    case MessageType::kReading:
    case MessageType::kStop:
    case MessageType::kBatteryReport:
    case MessageType::kTachoReport:
      return static_cast<MessageType>(id);
  }
  return std::nullopt;
}

MessageType TypeOf(const Message& message) {
  return std::visit(
      [](const auto& m) -> MessageType {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, Hello>) return MessageType::kHello;
        else if constexpr (std::is_same_v<T, HelloAck>) return MessageType::kHelloAck;
        else if constexpr (std::is_same_v<T, Heartbeat>) return MessageType::kHeartbeat;
        else if constexpr (std::is_same_v<T, Ack>) return MessageType::kAck;
        else if constexpr (std::is_same_v<T, ErrorMessage>) return MessageType::kError;
        else if constexpr (std::is_same_v<T, MoveTo>) return MessageType::kMoveTo;
        else if constexpr (std::is_same_v<T, MoveResult>) return MessageType::kMoveResult;
        else if constexpr (std::is_same_v<T, GetPose>) return MessageType::kGetPose;
        else if constexpr (std::is_same_v<T, PoseReport>) return MessageType::kPoseReport;
        else if constexpr (std::is_same_v<T, SetPose>) return MessageType::kSetPose;
        else if constexpr (std::is_same_v<T, SweepRequest>) return MessageType::kSweepRequest;
        else if constexpr (std::is_same_v<T, SweepReadings>) return MessageType::kSweepReadings;
        else if constexpr (std::is_same_v<T, ReadingRequest>) return MessageType::kReadingRequest;
        else if constexpr (std::is_same_v<T, Reading>) return MessageType::kReading;
        else if constexpr (std::is_same_v<T, BatteryReport>) return MessageType::kBatteryReport;
        else if constexpr (std::is_same_v<T, TachoReport>) return MessageType::kTachoReport;
        else {
          static_assert(std::is_same_v<T, Stop>, "every Message alternative has a type");
          return MessageType::kStop;
        }
      },
      message);
}

bool IsReliable(MessageType type) {
  return type != MessageType::kHeartbeat && type != MessageType::kAck && !IsStatusReport(type);
}

bool IsStatusReport(MessageType type) {
  return type == MessageType::kBatteryReport || type == MessageType::kTachoReport;
}

const char* ToString(MoveOutcome outcome) {
  switch (outcome) {
    case MoveOutcome::kArrived: return "arrived";
    case MoveOutcome::kBlocked: return "blocked";
    case MoveOutcome::kStopped: return "stopped";
    case MoveOutcome::kWatchdog: return "stopped by the watchdog";
  }
  return "?";
}

bool IsCommand(MessageType type) {
  switch (type) {
    case MessageType::kMoveTo:
    case MessageType::kGetPose:
    case MessageType::kSetPose:
    case MessageType::kSweepRequest:
    case MessageType::kReadingRequest:
    case MessageType::kStop:
      return true;
    default:
      return false;
  }
}

namespace {

template <typename T>
constexpr bool kNumbered = requires(T t) { t.command; };

// The reply type of each command (README "Session flow").
std::optional<MessageType> ReplyTypeOf(MessageType command) {
  switch (command) {
    case MessageType::kMoveTo: return MessageType::kMoveResult;
    case MessageType::kGetPose:
    case MessageType::kSetPose:
    case MessageType::kStop: return MessageType::kPoseReport;
    case MessageType::kSweepRequest: return MessageType::kSweepReadings;
    case MessageType::kReadingRequest: return MessageType::kReading;
    default: return std::nullopt;
  }
}

}  // namespace

CommandId CommandOf(const Message& message) {
  return std::visit(
      [](const auto& m) -> CommandId {
        if constexpr (kNumbered<std::decay_t<decltype(m)>>) {
          return m.command;
        } else {
          return 0;
        }
      },
      message);
}

Message WithCommand(Message message, CommandId command) {
  std::visit(
      [command](auto& m) {
        if constexpr (kNumbered<std::decay_t<decltype(m)>>) m.command = command;
      },
      message);
  return message;
}

bool Answers(const Message& reply, MessageType command, CommandId id) {
  if (CommandOf(reply) != id) return false;
  const MessageType type = TypeOf(reply);
  return type == MessageType::kError || ReplyTypeOf(command) == type;
}

}  // namespace nxtmap::protocol
