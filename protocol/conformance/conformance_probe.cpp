#include "protocol/conformance/conformance_probe.h"

#include <chrono>
#include <cstdio>

#include "common/angle.h"
#include "common/duration_text.h"

namespace nxtmap::conformance {
namespace {

using protocol::Message;
using protocol::MessageType;

}  // namespace

std::string Describe(const Pose2& pose) {
  char text[80];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.1f deg)", pose.x, pose.y, RadToDeg(pose.theta));
  return text;
}

std::string Describe(const Message& message) {
  std::string text = protocol::ToString(protocol::TypeOf(message));
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&message)) {
    text += std::string(" (") + protocol::ToString(e->kind) + ": " + e->text + ")";
  }
  return text;
}

Probe::Probe(RawLink& link, Duration reply_timeout) : link_(link), reply_timeout_(reply_timeout) {}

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
  // A status report (BATTERY_REPORT, since 1.1) answers no command: set aside.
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

Result<std::uint8_t> Probe::Command(const Message& command) {
  const std::uint8_t seq = link_.next_seq();
  acks_[seq] = 0;
  Result<std::uint8_t> sent = link_.Send(command);
  if (!sent) return sent.error();
  constexpr int kSends = 3;
  for (int send = 1;; ++send) {
    Status acked = AwaitAck(seq, reply_timeout_ / kSends);
    if (acked) return seq;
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
  const TimePoint deadline = link_.clock().Now() + timeout;
  while (inbox_.empty()) {
    const Duration left = deadline - link_.clock().Now();
    if (left <= Duration::zero()) {
      return MakeError(ErrorCode::kTimeout, "no " + awaited + " within " + MillisText(timeout));
    }
    Result<bool> got = Pump(left);
    if (!got) return got.error();
  }
  Message m = std::move(inbox_.front());
  inbox_.pop_front();
  return m;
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
  Result<std::uint8_t> seq = Command(command);
  if (!seq) return seq.error();
  Result<Message> got = Expect(reply, timeout);
  if (!got) {
    return MakeError(got.error().code,
                     std::string("to ") + Describe(command) + ": " + got.error().message);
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

}  // namespace nxtmap::conformance
