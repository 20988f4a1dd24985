#include "server/app/robot/replay_robot.h"

#include <array>
#include <variant>

#include "protocol/codec.h"
#include "protocol/frame_parser.h"
#include "server/app/robot/protocol_robot.h"

namespace nxtmap::app {
namespace {

bool IsCommand(const protocol::Message& m) { return protocol::IsCommand(protocol::TypeOf(m)); }

bool IsLinkHousekeeping(const protocol::Message& m) {
  return std::holds_alternative<protocol::Heartbeat>(m) || protocol::IsStatusReport(protocol::TypeOf(m)) ||
         std::holds_alternative<protocol::Ack>(m) || std::holds_alternative<protocol::Hello>(m) ||
         std::holds_alternative<protocol::HelloAck>(m);
}

// What a message looks like after the wire: the replay compares commands in wire form.
protocol::Message WireForm(const protocol::Message& m) {
  Result<protocol::Message> back = protocol::Decode(protocol::TypeOf(m), protocol::Encode(m));
  return back.ok() ? back.value() : m;
}

}  // namespace

Result<ReplayRobot> ReplayRobot::FromLog(const SessionLog& log) {
  std::vector<Event> events;
  // Per direction: the connection and the last reliable seq delivered, for dropping
  // retransmitted duplicates as the live Connection did.
  struct Seen {
    int connection = -1;
    std::optional<std::uint8_t> last_reliable_seq;
  };
  std::array<Seen, 2> seen;
  for (std::size_t i = 0; i < log.frames.size(); ++i) {
    const LoggedFrame& f = log.frames[i];
    const bool outgoing = f.direction == protocol::FrameDirection::kOutgoing;
    const auto bad = [&](const std::string& why) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "session log frame " + std::to_string(i + 1) + ": " + why);
    };
    protocol::FrameParser parser;
    parser.Feed(f.bytes);
    std::optional<protocol::Frame> frame = parser.Next();
    while (parser.Next().has_value()) {
    }
    if (!frame) continue;  // a corrupt frame: the live Connection dropped it too
    Seen& s = seen[outgoing ? 0 : 1];
    if (s.connection != f.connection) s = {f.connection, std::nullopt};
    if (frame->header.ack_requested()) {
      if (frame->header.retransmit() && s.last_reliable_seq == frame->header.seq) continue;
      s.last_reliable_seq = frame->header.seq;
    }
    const std::optional<protocol::MessageType> type = protocol::ToMessageType(frame->header.type);
    if (!type) continue;  // unknown types are counted and ignored by the live link
    Result<protocol::Message> message = protocol::Decode(*type, frame->payload());
    if (!message.ok()) return bad(message.error().ToString());
    if (IsLinkHousekeeping(*message)) continue;
    events.push_back({outgoing, std::move(message).value(), i, f.connection});
  }
  return ReplayRobot(std::move(events));
}

Status ReplayRobot::ExpectCommand(const protocol::Message& command) {
  while (cursor_ < events_.size() &&
         !(events_[cursor_].outgoing && IsCommand(events_[cursor_].message))) {
    ++cursor_;  // a stray reply (after a timeout in the live session) is skipped
  }
  if (cursor_ == events_.size()) {
    return MakeError(ErrorCode::kCancelled,
                     "the session log ends before " + DescribeCommand(command));
  }
  const protocol::Message& logged = events_[cursor_].message;
  if (!(logged == WireForm(command))) {
    if (std::holds_alternative<protocol::Stop>(logged)) {
      return MakeError(ErrorCode::kCancelled, "the live session was stopped here");
    }
    return MakeError(ErrorCode::kInternal, "replay diverged at log frame " +
                                               std::to_string(events_[cursor_].frame_index + 1) +
                                               ": the session asks for " +
                                               DescribeCommand(command) + ", the log has " +
                                               DescribeCommand(logged));
  }
  command_ = logged;
  command_connection_ = events_[cursor_].connection;
  ++cursor_;
  return {};
}

Result<protocol::Message> ReplayRobot::NextReply(const protocol::Message& command) {
  while (cursor_ < events_.size() && events_[cursor_].outgoing && command_ &&
         events_[cursor_].message == *command_ &&
         events_[cursor_].connection != command_connection_) {
    command_connection_ = events_[cursor_++].connection;  // sent again after a reconnect
  }
  if (cursor_ < events_.size() && events_[cursor_].outgoing) {
    const bool stopped = std::holds_alternative<protocol::Stop>(events_[cursor_].message);
    return MakeError(stopped ? ErrorCode::kCancelled : ErrorCode::kTimeout,
                     DescribeCommand(command) + ": no reply in the log" +
                         (stopped ? " (the live session was stopped)" : ""));
  }
  if (cursor_ == events_.size()) {
    return MakeError(ErrorCode::kTimeout,
                     DescribeCommand(command) + ": the log ends before its reply");
  }
  return events_[cursor_++].message;
}

namespace {

template <typename T>
Result<T> As(const protocol::Message& command, Result<protocol::Message> got) {
  if (!got.ok()) return got.error();
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*got)) {
    return MakeError(ErrorCode::kDevice,
                     DescribeCommand(command) + ": robot refused it: " + e->text);
  }
  if (const auto* t = std::get_if<T>(&*got)) return *t;
  return MakeError(ErrorCode::kProtocol, DescribeCommand(command) + ": unexpected " +
                                             protocol::ToString(protocol::TypeOf(*got)));
}

}  // namespace

Result<RobotMoveResult> ReplayRobot::MoveTo(const Pose2& target) {
  const protocol::Message command = protocol::MoveTo{target};
  if (Status s = ExpectCommand(command); !s.ok()) return s.error();
  Result<protocol::MoveResult> r = As<protocol::MoveResult>(command, NextReply(command));
  if (!r.ok()) return r.error();
  return ToRobotMoveResult(*r);
}

Result<Pose2> ReplayRobot::GetPose() {
  const protocol::Message command = protocol::GetPose{};
  if (Status s = ExpectCommand(command); !s.ok()) return s.error();
  Result<protocol::PoseReport> r = As<protocol::PoseReport>(command, NextReply(command));
  if (!r.ok()) return r.error();
  return r->odom_pose;
}

Status ReplayRobot::SetPose(const Pose2& pose) {
  const protocol::Message command = protocol::SetPose{pose};
  if (Status s = ExpectCommand(command); !s.ok()) return s;
  Result<protocol::PoseReport> r = As<protocol::PoseReport>(command, NextReply(command));
  if (!r.ok()) return r.error();
  return {};
}

Result<std::vector<SonarReading>> ReplayRobot::Sweep(const SweepSpec& spec) {
  const protocol::Message command = protocol::SweepRequest{spec.count, spec.step_rad};
  if (Status s = ExpectCommand(command); !s.ok()) return s.error();
  std::vector<std::optional<SonarReading>> slots(static_cast<std::size_t>(std::max(0, spec.count)));
  std::size_t filled = 0;
  while (filled < slots.size()) {
    Result<protocol::SweepReadings> part = As<protocol::SweepReadings>(command, NextReply(command));
    if (!part.ok()) return part.error();
    if (part->first_index < 0 ||
        static_cast<std::size_t>(part->first_index) + part->readings.size() > slots.size()) {
      return MakeError(ErrorCode::kProtocol, DescribeCommand(command) + ": readings out of range");
    }
    for (std::size_t i = 0; i < part->readings.size(); ++i) {
      auto& slot = slots[static_cast<std::size_t>(part->first_index) + i];
      if (!slot) ++filled;
      slot = part->readings[i];
    }
  }
  std::vector<SonarReading> readings;
  for (const auto& slot : slots) readings.push_back(*slot);
  return readings;
}

bool ReplayRobot::IsSessionStep(protocol::MessageType type) {
  return protocol::IsCommand(type) && type != protocol::MessageType::kStop;
}

int ReplayRobot::RemainingCommands() const {
  int n = 0;
  for (std::size_t i = cursor_; i < events_.size(); ++i) {
    if (events_[i].outgoing && IsSessionStep(protocol::TypeOf(events_[i].message))) {
      ++n;
    }
  }
  return n;
}

}  // namespace nxtmap::app
