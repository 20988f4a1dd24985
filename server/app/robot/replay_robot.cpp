#include "server/app/robot/replay_robot.h"

#include <algorithm>
#include <array>
#include <utility>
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
  std::vector<Segment> segments{{0, std::nullopt}};
  auto next_continue = log.continues.begin();
  for (std::size_t i = 0; i < log.frames.size(); ++i) {
    // A continued session's link begins: its own numbering and its own duplicates.
    for (; next_continue != log.continues.end() && next_continue->first_frame <= i; ++next_continue) {
      segments.push_back({events.size(), next_continue->alignment});
      seen = {};
    }
    const LoggedFrame& f = log.frames[i];
    const bool outgoing = f.direction == protocol::FrameDirection::kOutgoing;
    const auto bad = [&](const std::string& why) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "session log line " + std::to_string(f.line) + " (frame " +
                           std::to_string(i + 1) + "): " + why);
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
    events.push_back({outgoing, std::move(message).value(), f.line});
  }
  for (; next_continue != log.continues.end(); ++next_continue) {
    segments.push_back({events.size(), next_continue->alignment});
  }
  return ReplayRobot(std::move(events), std::move(segments));
}

std::size_t ReplayRobot::SegmentEnd() const {
  return segment_ + 1 < segments_.size() ? segments_[segment_ + 1].first : events_.size();
}

Result<bool> ReplayRobot::EnterNextSegment() {
  std::optional<Error> unanswered;  // the last alignment passed over, which got no reply
  while (segment_ + 1 < segments_.size()) {
    ++segment_;
    cursor_ = segments_[segment_].first;
    last_number_ = 0;
    unanswered.reset();
    const std::optional<Pose2>& alignment = segments_[segment_].alignment;
    if (!alignment) return true;
    const std::size_t end = SegmentEnd();
    std::size_t at = cursor_;
    while (at < end && !(events_[at].outgoing && IsCommand(events_[at].message))) ++at;
    const protocol::Message set_pose = protocol::SetPose{*alignment};
    // Not sent: the continued session was stopped before it went live.
    if (at == end || !(protocol::WithCommand(events_[at].message, 0) == WireForm(set_pose))) return true;
    cursor_ = at + 1;
    last_number_ = protocol::CommandOf(events_[at].message);
    const std::vector<protocol::Message> answers = AnswersOf(at);
    if (answers.empty()) {
      unanswered = NoReply(at, set_pose);  // the link went at once; a later segment may go on
      continue;
    }
    if (const auto* e = std::get_if<protocol::ErrorMessage>(&answers.front())) {
      return MakeError(ErrorCode::kDevice, DescribeCommand(set_pose) + ": robot refused it: " + e->text);
    }
    return true;
  }
  at_end_ = true;
  if (unanswered) return *unanswered;
  return false;
}

Result<std::size_t> ReplayRobot::ExpectCommand(const protocol::Message& command) {
  for (;;) {
    // Passed over: replies (those of this number come later, in AnswersOf), and commands
    // sent again under the last number (after a reconnect).
    const std::size_t end = SegmentEnd();
    while (cursor_ < end && !(events_[cursor_].outgoing && IsCommand(events_[cursor_].message) &&
                              protocol::CommandOf(events_[cursor_].message) != last_number_)) {
      ++cursor_;
    }
    const bool stopped = cursor_ < end && std::holds_alternative<protocol::Stop>(events_[cursor_].message);
    if (cursor_ == end || stopped) {
      Result<bool> entered = EnterNextSegment();
      if (!entered.ok()) return entered.error();
      if (*entered) continue;
      if (stopped) {
        return MakeError(ErrorCode::kCancelled, "the live session was stopped here (log line " +
                                                    std::to_string(events_[cursor_].line) + ")");
      }
      return MakeError(ErrorCode::kCancelled, "the session log ends before " + DescribeCommand(command));
    }
    const Event& e = events_[cursor_];
    if (!(protocol::WithCommand(e.message, 0) == WireForm(command))) {
      return MakeError(ErrorCode::kInternal, "replay diverged at log line " + std::to_string(e.line) +
                                                 ": the session asks for " + DescribeCommand(command) +
                                                 ", the log has " + DescribeCommand(e.message));
    }
    last_number_ = protocol::CommandOf(e.message);
    return cursor_++;
  }
}

std::vector<protocol::Message> ReplayRobot::AnswersOf(std::size_t at) const {
  const protocol::MessageType type = protocol::TypeOf(events_[at].message);
  const protocol::CommandId id = protocol::CommandOf(events_[at].message);
  std::vector<protocol::Message> answers;
  for (std::size_t i = at + 1; i < SegmentEnd(); ++i) {
    const Event& e = events_[i];
    if (e.outgoing) {
      // The live session waited for these answers until it sent its next command.
      if (IsCommand(e.message) && protocol::CommandOf(e.message) != id) break;
      continue;
    }
    if (protocol::Answers(e.message, type, id)) answers.push_back(e.message);
  }
  return answers;
}

Error ReplayRobot::NoReply(std::size_t at, const protocol::Message& command) const {
  const protocol::CommandId id = protocol::CommandOf(events_[at].message);
  for (std::size_t i = at + 1; i < SegmentEnd(); ++i) {
    const Event& e = events_[i];
    if (!e.outgoing || !IsCommand(e.message) || protocol::CommandOf(e.message) == id) continue;
    const bool stopped = std::holds_alternative<protocol::Stop>(e.message);
    return MakeError(stopped ? ErrorCode::kCancelled : ErrorCode::kTimeout,
                     DescribeCommand(command) + ": no reply in the log before line " +
                         std::to_string(e.line) +
                         (stopped ? " (the live session was stopped)" : ""));
  }
  return MakeError(ErrorCode::kTimeout, DescribeCommand(command) +
                                            ": the log ends before its reply (sent at line " +
                                            std::to_string(events_[at].line) + ")");
}

Result<protocol::Message> ReplayRobot::Exchange(const protocol::Message& command) {
  for (;;) {
    Result<std::size_t> at = ExpectCommand(command);
    if (!at.ok()) return at.error();
    const std::vector<protocol::Message> answers = AnswersOf(*at);
    if (!answers.empty()) return answers.front();  // the live Request took the first
    Result<bool> entered = EnterNextSegment();
    if (!entered.ok()) return entered.error();
    if (*entered) continue;
    return NoReply(*at, command);
  }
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
  for (int attempt = 0;; ++attempt) {
    const std::size_t segment = segment_;
    Result<protocol::MoveResult> r = As<protocol::MoveResult>(command, Exchange(command));
    if (segment_ != segment) attempt = 0;  // the continued session's first, live
    if (!r.ok()) return r.error();
    if (AskAgainAfterMove(*r, attempt)) continue;
    return ToRobotMoveResult(*r);
  }
}

Result<Pose2> ReplayRobot::GetPose() {
  const protocol::Message command = protocol::GetPose{};
  Result<protocol::PoseReport> r = As<protocol::PoseReport>(command, Exchange(command));
  if (!r.ok()) return r.error();
  return r->odom_pose;
}

Status ReplayRobot::SetPose(const Pose2& pose) {
  const protocol::Message command = protocol::SetPose{pose};
  Result<protocol::PoseReport> r = As<protocol::PoseReport>(command, Exchange(command));
  if (!r.ok()) return r.error();
  return {};
}

Result<std::vector<SonarReading>> ReplayRobot::Sweep(const SweepSpec& spec) {
  const protocol::Message command = protocol::SweepRequest{spec.count, spec.step_rad};
  for (int attempt = 0;; ++attempt) {
    const std::size_t segment = segment_;
    Result<std::size_t> at = ExpectCommand(command);
    if (segment_ != segment) attempt = 0;  // the continued session's first, live
    if (!at.ok()) return at.error();
    // As protocol::RequestSweep: the total of the first frame; the first copy of a reading.
    std::vector<std::optional<SonarReading>> slots;
    std::optional<int> total;
    std::size_t filled = 0;
    for (const protocol::Message& answer : AnswersOf(*at)) {
      Result<protocol::SweepReadings> part = As<protocol::SweepReadings>(command, answer);
      if (!part.ok()) return part.error();
      if (!total) {
        total = std::clamp(part->total, 0, spec.count);
        slots.resize(static_cast<std::size_t>(*total));
      }
      for (std::size_t i = 0; i < part->readings.size(); ++i) {
        const std::size_t index = static_cast<std::size_t>(part->first_index) + i;
        if (index >= slots.size() || slots[index]) continue;
        slots[index] = part->readings[i];
        ++filled;
      }
      if (filled == slots.size()) break;
    }
    if (!total || filled < slots.size()) {
      Result<bool> entered = EnterNextSegment();
      if (!entered.ok()) return entered.error();
      if (*entered) {  // the whole sweep again, as the continued session asked its live robot
        attempt = -1;
        continue;
      }
      return NoReply(*at, command);
    }
    std::vector<SonarReading> readings;
    for (const auto& slot : slots) readings.push_back(*slot);
    if (static_cast<int>(readings.size()) == spec.count ||
        !AskAgainAfterSweep(readings.size(), spec.count, attempt)) {
      if (static_cast<int>(readings.size()) != spec.count) {
        return MakeError(ErrorCode::kDevice, DescribeCommand(command) +
                                                 ": the robot ended the sweep early");
      }
      return readings;
    }
  }
}

bool ReplayRobot::IsSessionStep(protocol::MessageType type) {
  return protocol::IsCommand(type) && type != protocol::MessageType::kStop;
}

int ReplayRobot::RemainingCommands() const {
  int n = 0;
  protocol::CommandId last = last_number_;
  std::size_t next_segment = segment_ + 1;
  for (std::size_t i = cursor_; i < events_.size(); ++i) {
    for (; next_segment < segments_.size() && segments_[next_segment].first <= i; ++next_segment) {
      last = 0;  // a continued session's numbering starts again
    }
    const Event& e = events_[i];
    if (!e.outgoing || !IsCommand(e.message)) continue;
    const protocol::CommandId id = protocol::CommandOf(e.message);
    if (id == last) continue;  // sent again after a reconnect
    last = id;
    if (IsSessionStep(protocol::TypeOf(e.message))) ++n;
  }
  return n;
}

}  // namespace nxtmap::app
