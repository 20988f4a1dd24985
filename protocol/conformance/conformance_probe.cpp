#include "protocol/conformance/conformance_probe.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "common/angle.h"
#include "common/duration_text.h"

namespace nxtmap::conformance {
namespace {

using protocol::Message;
using protocol::MessageType;

// An ERROR that answers no command: version mismatch, unknown command, not authorised,
// busy with another server (README sections 5 and 7). Carrying 0 is right for those.
bool MayBeUnnumbered(const Message& m) {
  const auto* e = std::get_if<protocol::ErrorMessage>(&m);
  return e && (e->kind == protocol::ErrorKind::kUnknownCommand ||
               e->kind == protocol::ErrorKind::kVersionMismatch ||
               e->kind == protocol::ErrorKind::kNotAuthorised);
}

}  // namespace

std::string Describe(const Pose2& pose) {
  char text[80];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.1f deg)", pose.x, pose.y, RadToDeg(pose.theta));
  return text;
}

std::string Describe(const Message& message) {
  std::string text = protocol::ToString(protocol::TypeOf(message));
  const protocol::CommandId number = protocol::CommandOf(message);
  if (number != 0) text += " #" + std::to_string(number);
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&message)) {
    text += std::string(" (") + protocol::ToString(e->kind) + ": " + e->text + ")";
  } else if (const auto* r = std::get_if<protocol::MoveResult>(&message)) {
    text += std::string(" (") + protocol::ToString(r->outcome) + ")";
  }
  return text;
}

Probe::Probe(RawLink& link, Duration reply_timeout) : link_(link), reply_timeout_(reply_timeout) {}

protocol::CommandId Probe::TakeNumber() {
  const protocol::CommandId n = next_number_;
  next_number_ = next_number_ == 65535 ? 1 : static_cast<protocol::CommandId>(next_number_ + 1);
  return n;
}

void Probe::Note(const RawFrame& frame) {
  const protocol::FrameHeader& h = frame.header;
  if (h.has_ack()) ++acks_[h.ack];
  if (h.type == static_cast<std::uint8_t>(MessageType::kAck)) {
    if (ack_violation_.empty() && (!h.has_ack() || h.ack_requested() || !frame.payload.empty())) {
      ack_violation_ = "an ACK frame (seq " + std::to_string(h.seq) + ") with flags " +
                       std::to_string(h.flags) + " and " + std::to_string(frame.payload.size()) +
                       " payload bytes";
    }
    return;
  }
  if (frame.repeat || !frame.message) return;
  if (std::holds_alternative<protocol::Heartbeat>(*frame.message)) return;
  // A status report (BATTERY_REPORT) answers no command: set aside.
  if (protocol::IsStatusReport(protocol::TypeOf(*frame.message))) {
    status_reports_.push_back(*frame.message);
    return;
  }
  inbox_.push_back(*frame.message);
}

Result<bool> Probe::Pump(Duration timeout) {
  Result<std::optional<RawFrame>> frame = link_.Read(timeout);
  if (!frame) return frame.error();
  if (!frame->has_value()) return false;
  Note(**frame);
  return true;
}

Status Probe::AwaitAck(std::uint8_t seq, Duration timeout) {
  const TimePoint deadline = link_.clock().Now() + timeout;
  while (acks_[seq] == 0) {
    const Duration left = deadline - link_.clock().Now();
    if (left <= Duration::zero()) {
      return MakeError(ErrorCode::kTimeout,
                       "no ACK of seq " + std::to_string(seq) + " within " + MillisText(timeout));
    }
    Result<bool> got = Pump(left);
    if (!got) return got.error();
  }
  return Status::Ok();
}

Result<SentCommand> Probe::Command(const Message& message) {
  Message command = message;
  const MessageType type = protocol::TypeOf(command);
  if (protocol::IsCommand(type) && protocol::CommandOf(command) == 0) {
    command = protocol::WithCommand(command, TakeNumber());
  }
  awaited_ = protocol::CommandOf(command);
  const std::uint8_t seq = link_.next_seq();
  acks_[seq] = 0;
  Result<std::uint8_t> sent = link_.Send(command);
  if (!sent) return sent.error();
  constexpr int kSends = 3;
  for (int send = 1;; ++send) {
    Status acked = AwaitAck(seq, reply_timeout_ / kSends);
    if (acked) return SentCommand{seq, awaited_};
    if (acked.error().code != ErrorCode::kTimeout) return acked.error();
    if (send == kSends) {
      return MakeError(ErrorCode::kTimeout, std::string("no ACK of ") + Describe(command) +
                                                " (seq " + std::to_string(seq) + ") after " +
                                                std::to_string(kSends) + " sends in " +
                                                MillisText(reply_timeout_));
    }
    if (Status s = link_.Resend(command, seq); !s) return s.error();
  }
}

Result<Message> Probe::NextReply(Duration timeout, const std::string& awaited) {
  return NextReplyOf({awaited_}, timeout, awaited);
}

Result<Message> Probe::NextReplyOf(std::initializer_list<protocol::CommandId> numbers,
                                   Duration timeout, const std::string& awaited) {
  const TimePoint deadline = link_.clock().Now() + timeout;
  const bool any = std::find(numbers.begin(), numbers.end(), 0) != numbers.end();
  for (;;) {
    while (!inbox_.empty()) {
      Message m = std::move(inbox_.front());
      inbox_.pop_front();
      const protocol::CommandId n = protocol::CommandOf(m);
      if (any || std::find(numbers.begin(), numbers.end(), n) != numbers.end()) {
        if (!any) ++numbers_.replies;
        return m;
      }
      if (n != 0) {
        ++numbers_.ignored;
        continue;
      }
      ++numbers_.replies;
      if (!MayBeUnnumbered(m) && numbers_.unnumbered++ == 0) {
        numbers_.first_violation =
            Describe(m) + " without a command number, awaited #" +
            std::to_string(*numbers.begin());
      }
      return m;
    }
    const Duration left = deadline - link_.clock().Now();
    if (left <= Duration::zero()) {
      return MakeError(ErrorCode::kTimeout, "no " + awaited + " within " + MillisText(timeout));
    }
    Result<bool> got = Pump(left);
    if (!got) return got.error();
  }
}

Result<Message> Probe::Expect(MessageType type, Duration timeout) {
  Result<Message> got = NextReply(timeout, protocol::ToString(type));
  if (!got) return got;
  if (protocol::TypeOf(*got) != type) {
    return MakeError(ErrorCode::kProtocol, std::string("expected ") + protocol::ToString(type) +
                                               ", got " + Describe(*got));
  }
  return got;
}

Result<Message> Probe::Ask(const Message& command, MessageType reply, Duration timeout) {
  Result<SentCommand> sent = Command(command);
  if (!sent) return sent.error();
  Result<Message> got = Expect(reply, timeout);
  if (!got) {
    return MakeError(got.error().code,
                     std::string("to ") + Describe(protocol::WithCommand(command, sent->number)) +
                         ": " + got.error().message);
  }
  return got;
}

Result<std::vector<RawFrame>> Probe::Listen(Duration duration) {
  std::vector<RawFrame> frames;
  const TimePoint deadline = link_.clock().Now() + duration;
  for (;;) {
    const Duration left = deadline - link_.clock().Now();
    if (left <= Duration::zero()) return frames;
    Result<std::optional<RawFrame>> frame = link_.Read(left);
    if (!frame) return frame.error();
    if (!frame->has_value()) return frames;
    Note(**frame);
    frames.push_back(std::move(**frame));
  }
}

void Probe::Drain(Duration duration) {
  (void)Listen(duration);
  inbox_.clear();
}

void Probe::DrainUntilQuiet(Duration quiet, Duration limit) {
  const TimePoint deadline = link_.clock().Now() + limit;
  while (link_.clock().Now() < deadline) {
    Result<std::vector<RawFrame>> frames = Listen(std::min(quiet, deadline - link_.clock().Now()));
    if (!frames) break;
    const bool news = std::any_of(frames->begin(), frames->end(), [](const RawFrame& f) {
      return f.message && !std::holds_alternative<protocol::Ack>(*f.message) &&
             !std::holds_alternative<protocol::Heartbeat>(*f.message);
    });
    if (!news) break;
  }
  inbox_.clear();
}

}  // namespace nxtmap::conformance
