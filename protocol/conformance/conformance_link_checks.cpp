// The conformance checks of the link itself (protocol/README.md sections 1 to 7): version
// refusal, acknowledgements, the robot's retransmissions, duplicates, bad frames, unknown
// types, bad payloads, heartbeats, and the audit of the robot's sequence numbers. They run
// from the bench checks' table (conformance_bench_checks.cpp), the audit last.

#include "common/duration_text.h"
#include "protocol/conformance/conformance_link_checks.h"

#include <array>
#include <chrono>
#include <vector>

#include "protocol/cobs.h"
#include "protocol/codec.h"
#include "protocol/crc16.h"
#include "protocol/conformance/conformance_bench_pose.h"
#include "protocol/conformance/conformance_checks.h"

namespace nxtmap::conformance::checks {
namespace {

using namespace std::chrono_literals;
using protocol::FrameHeader;
using protocol::Message;
using protocol::MessageType;

// Long enough for two heartbeats at 1 s with room for a loaded machine.
constexpr Duration kHeartbeatListen = std::chrono::milliseconds(3200);

std::uint8_t TypeId(MessageType type) { return static_cast<std::uint8_t>(type); }

FrameHeader ReliableHeader(MessageType type, std::uint8_t seq) {
  return {protocol::kProtocolMajor, TypeId(type), seq, 0, protocol::kFlagAckRequested};
}

// A complete frame whose CRC is wrong (COBS and delimiters valid).
std::vector<std::uint8_t> FrameWithBadCrc(const FrameHeader& h) {
  std::vector<std::uint8_t> raw = {h.version, h.type, h.seq, h.ack, h.flags};
  const std::uint16_t crc = protocol::Crc16(raw) ^ 0x0101;
  raw.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  raw.push_back(static_cast<std::uint8_t>(crc >> 8));
  std::vector<std::uint8_t> out(protocol::CobsMaxEncodedSize(raw.size()) + 2, 0);
  const std::size_t n = protocol::CobsEncode(raw, std::span(out).subspan(1, out.size() - 2));
  out.resize(n + 2);
  out.back() = protocol::kDelimiter;
  return out;
}

void Append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}

// After the replies that were expected, the next reply must be the one to a fresh
// READING_REQUEST: anything before it was a reply the robot should not have sent.
Outcome ExpectNothingElse(Suite& s, const std::string& what_would_be_wrong) {
  Result<std::uint8_t> seq = s.probe.Command(protocol::ReadingRequest{});
  if (!seq) return Fail(seq.error().message);
  Result<Message> next = s.probe.NextReply(s.options.reply_timeout, "READING");
  if (!next) return Fail("to the READING_REQUEST that followed: " + next.error().message);
  if (protocol::TypeOf(*next) != MessageType::kReading) {
    return Fail(what_would_be_wrong + ": " + Describe(*next) + " came before the READING");
  }
  return Pass("");
}

}  // namespace

Outcome VersionRefusal(Suite& s) {
  RawLink& link = s.probe.link();
  const protocol::Hello hello{2, 3, "conformance"};
  FrameHeader h = ReliableHeader(MessageType::kHello, link.TakeSeq());
  h.version = 2;  // HELLO is version-independent (README section 7)
  s.probe.ResetAcks(h.seq);
  if (Status sent = link.SendFrame(h, protocol::Encode(hello)); !sent) {
    return Fail(sent.error().message);
  }
  if (Status acked = s.probe.AwaitAck(h.seq, s.options.reply_timeout); !acked) {
    return Fail("HELLO 2.3: " + acked.error().message);
  }
  Result<Message> reply = s.probe.Expect(MessageType::kError, s.options.reply_timeout);
  if (!reply) return Fail("to HELLO 2.3: " + reply.error().message);
  const auto& error = std::get<protocol::ErrorMessage>(*reply);
  if (error.kind != protocol::ErrorKind::kVersionMismatch) {
    return Fail("HELLO 2.3 answered by " + Describe(*reply) + ", not version mismatch");
  }
  return Pass("HELLO 2.3 refused: ERROR version mismatch \"" + error.text + "\"");
}

Outcome Acknowledgement(Suite& s) {
  const TimePoint sent = s.probe.link().clock().Now();
  Result<std::uint8_t> seq = s.probe.Command(protocol::GetPose{});
  if (!seq) return Fail(seq.error().message);
  const Duration latency = s.probe.link().clock().Now() - sent;
  Result<Message> reply = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail("to GET_POSE: " + reply.error().message);
  if (!s.probe.ack_format_violation().empty()) return Fail(s.probe.ack_format_violation());
  if (s.probe.AcksOf(*seq) != 1) {
    return Fail("GET_POSE (seq " + std::to_string(*seq) + ") acknowledged " +
                std::to_string(s.probe.AcksOf(*seq)) + " times, sent once");
  }
  return Pass("ACK of seq " + std::to_string(*seq) + " after " + MillisText(latency) +
              "; every ACK so far well formed");
}

Outcome RobotRetransmits(Suite& s) {
  RawLink& link = s.probe.link();
  link.set_auto_ack(false);
  const std::uint8_t our_seq = link.next_seq();
  if (Result<std::uint8_t> sent = link.Send(protocol::GetPose{}); !sent) {
    link.set_auto_ack(true);
    return Fail(sent.error().message);
  }
  bool acked_ours = false;
  std::optional<RawFrame> first, again;
  const TimePoint deadline = link.clock().Now() + s.options.reply_timeout;
  while (!again && link.clock().Now() < deadline) {
    Result<std::optional<RawFrame>> frame = link.Read(deadline - link.clock().Now());
    if (!frame) {
      link.set_auto_ack(true);
      return Fail(frame.error().message);
    }
    if (!frame->has_value()) break;
    const RawFrame& f = **frame;
    if (f.header.has_ack() && f.header.ack == our_seq) acked_ours = true;
    if (f.header.type != TypeId(MessageType::kPoseReport)) continue;
    if (!first) {
      first = f;
    } else if (f.header.seq == first->header.seq) {
      again = f;
    }
  }
  link.set_auto_ack(true);
  if (!first) return Fail("no POSE_REPORT to GET_POSE within " + MillisText(s.options.reply_timeout));
  if (!again) {
    return Fail("the unacknowledged POSE_REPORT (seq " + std::to_string(first->header.seq) +
                ") was not sent again within " + MillisText(s.options.reply_timeout));
  }
  if (Status acked = link.SendAck(first->header.seq); !acked) return Fail(acked.error().message);
  const TimePoint ack_time = link.clock().Now();
  if (!acked_ours) return Fail("the GET_POSE was not acknowledged");
  if (!again->header.retransmit()) {
    return Fail("the POSE_REPORT was sent again without IS_RETRANSMIT");
  }
  if (again->payload != first->payload) {
    return Fail("the POSE_REPORT was sent again with a different payload");
  }
  // Once acknowledged, no more copies (one already on its way is forgiven).
  Result<std::vector<RawFrame>> after = s.probe.Listen(1200ms);
  if (!after) return Fail(after.error().message);
  for (const RawFrame& f : *after) {
    if (f.header.type == TypeId(MessageType::kPoseReport) && f.header.seq == first->header.seq &&
        f.at > ack_time + 100ms) {
      return Fail("the POSE_REPORT was sent again after its ACK");
    }
  }
  return Pass("POSE_REPORT seq " + std::to_string(first->header.seq) +
              " sent again with IS_RETRANSMIT after " + MillisText(again->at - first->at) +
              "; no copy after the ACK");
}

Outcome Duplicates(Suite& s) {
  RawLink& link = s.probe.link();
  const protocol::GetPose command;
  const std::uint8_t seq = link.next_seq();
  s.probe.ResetAcks(seq);
  if (Result<std::uint8_t> sent = link.Send(command); !sent) return Fail(sent.error().message);
  if (Status again = link.Resend(command, seq); !again) return Fail(again.error().message);
  const TimePoint deadline = link.clock().Now() + s.options.reply_timeout;
  Result<Message> reply = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail("to GET_POSE: " + reply.error().message);
  while (s.probe.AcksOf(seq) < 2 && link.clock().Now() < deadline) {
    if (Status acked = s.probe.AwaitAck(seq, deadline - link.clock().Now()); !acked) break;
    if (s.probe.AcksOf(seq) < 2) (void)s.probe.Listen(50ms);
  }
  if (s.probe.AcksOf(seq) != 2) {
    return Fail("GET_POSE sent twice with seq " + std::to_string(seq) + " was acknowledged " +
                std::to_string(s.probe.AcksOf(seq)) + " times, not twice");
  }
  Outcome rest = ExpectNothingElse(s, "the repeated GET_POSE was executed again");
  if (rest.verdict != Verdict::kPass) return rest;
  return Pass("GET_POSE sent twice with seq " + std::to_string(seq) +
              " (the second with IS_RETRANSMIT): 2 ACKs, 1 POSE_REPORT");
}

Outcome BadFrames(Suite& s) {
  RawLink& link = s.probe.link();
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint8_t> dropped_seqs;
  // Garbage between frames (README section 1: a receiver resyncs at the next 0x00).
  Append(bytes, {0x00, 0x13, 0x37, 0xC0, 0xFF, 0x42, 0x00, 0x7E, 0x01, 0x02, 0x00});
  // A corrupted CRC.
  const FrameHeader bad_crc = ReliableHeader(MessageType::kGetPose, link.TakeSeq());
  dropped_seqs.push_back(bad_crc.seq);
  Append(bytes, FrameWithBadCrc(bad_crc));
  // A truncated SET_POSE (cut in the middle, then a delimiter).
  const FrameHeader cut = ReliableHeader(MessageType::kSetPose, link.TakeSeq());
  dropped_seqs.push_back(cut.seq);
  std::vector<std::uint8_t> whole =
      protocol::EncodeFrame(cut, protocol::Encode(protocol::SetPose{MakePose(1, 1, 1)}));
  whole.resize(whole.size() / 2);
  Append(bytes, whole);
  // An overlong run (longer than any frame).
  bytes.push_back(0x00);
  for (int i = 0; i < 90; ++i) bytes.push_back(static_cast<std::uint8_t>(0x20 + i));
  bytes.push_back(0x00);
  // The reserved flag bit set (README section 3: dropped).
  FrameHeader reserved = ReliableHeader(MessageType::kGetPose, link.TakeSeq());
  reserved.flags |= 0x08;
  dropped_seqs.push_back(reserved.seq);
  Append(bytes, protocol::EncodeFrame(reserved, {}));
  // Another major version on a version-dependent type (README section 7: dropped).
  FrameHeader other_version = ReliableHeader(MessageType::kSetPose, link.TakeSeq());
  other_version.version = 2;
  dropped_seqs.push_back(other_version.seq);
  Append(bytes, protocol::EncodeFrame(other_version,
                                      protocol::Encode(protocol::SetPose{MakePose(2, 2, 2)})));
  // Garbage with no delimiter after it, then the good frame at once: its leading 0x00 must
  // flush the garbage.
  Append(bytes, {0x05, 0x11, 0x22});
  const FrameHeader good = ReliableHeader(MessageType::kGetPose, link.TakeSeq());
  Append(bytes, protocol::EncodeFrame(good, {}));
  for (std::uint8_t seq : dropped_seqs) s.probe.ResetAcks(seq);
  s.probe.ResetAcks(good.seq);
  if (Status sent = link.SendBytes(bytes); !sent) return Fail(sent.error().message);

  if (Status acked = s.probe.AwaitAck(good.seq, s.options.reply_timeout); !acked) {
    return Fail("the good GET_POSE after the bad frames: " + acked.error().message);
  }
  Result<Message> reply = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail("the good GET_POSE after the bad frames: " + reply.error().message);
  const Pose2 pose = std::get<protocol::PoseReport>(*reply).odom_pose;
  if (!PosesMatch(pose, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("a bad SET_POSE was executed: the pose is now " + Describe(pose));
  }
  for (std::uint8_t seq : dropped_seqs) {
    if (s.probe.AcksOf(seq) != 0) {
      return Fail("a bad frame (seq " + std::to_string(seq) + ") was acknowledged");
    }
  }
  Outcome rest = ExpectNothingElse(s, "a bad frame was answered");
  if (rest.verdict != Verdict::kPass) return rest;
  return Pass(
      "garbage, bad CRC, truncated, overlong, reserved flag, version 2: none acknowledged "
      "or executed; the GET_POSE right after them answered");
}

Outcome UnknownType(Suite& s) {
  RawLink& link = s.probe.link();
  const FrameHeader h{protocol::kProtocolMajor, 0x7E, link.TakeSeq(), 0,
                      protocol::kFlagAckRequested};
  s.probe.ResetAcks(h.seq);
  const std::array<std::uint8_t, 3> payload = {1, 2, 3};
  if (Status sent = link.SendFrame(h, payload); !sent) return Fail(sent.error().message);
  if (Status acked = s.probe.AwaitAck(h.seq, s.options.reply_timeout); !acked) {
    return Fail("a reliable frame of type 0x7e: " + acked.error().message);
  }
  // README section 5: "a receiver may answer a reliable one with ERROR unknown command".
  Result<std::uint8_t> seq = s.probe.Command(protocol::GetPose{});
  if (!seq) return Fail(seq.error().message);
  Result<Message> reply = s.probe.NextReply(s.options.reply_timeout, "POSE_REPORT");
  if (!reply) return Fail("to the GET_POSE after it: " + reply.error().message);
  std::string answered = "ignored";
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*reply)) {
    if (e->kind != protocol::ErrorKind::kUnknownCommand) {
      return Fail("type 0x7e answered by " + Describe(*reply));
    }
    answered = "answered by ERROR unknown command";
    reply = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
    if (!reply) return Fail("to the GET_POSE after it: " + reply.error().message);
  } else if (protocol::TypeOf(*reply) != MessageType::kPoseReport) {
    return Fail("expected POSE_REPORT after type 0x7e, got " + Describe(*reply));
  }
  return Pass("type 0x7e acknowledged and " + answered + "; GET_POSE answered after it");
}

Outcome BadPayload(Suite& s) {
  RawLink& link = s.probe.link();
  const FrameHeader h = ReliableHeader(MessageType::kSetPose, link.TakeSeq());
  s.probe.ResetAcks(h.seq);
  const std::array<std::uint8_t, 3> short_pose = {0x10, 0x27, 0x00};  // 3 of 10 bytes
  if (Status sent = link.SendFrame(h, short_pose); !sent) return Fail(sent.error().message);
  if (Status acked = s.probe.AwaitAck(h.seq, s.options.reply_timeout); !acked) {
    return Fail("a SET_POSE with a 3-byte payload: " + acked.error().message);
  }
  Result<std::uint8_t> seq = s.probe.Command(protocol::GetPose{});
  if (!seq) return Fail(seq.error().message);
  Result<Message> reply = s.probe.NextReply(s.options.reply_timeout, "POSE_REPORT");
  if (!reply) return Fail("to the GET_POSE after it: " + reply.error().message);
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*reply)) {
    (void)e;  // an ERROR for it is allowed; what matters is that nothing was executed
    reply = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
    if (!reply) return Fail("to the GET_POSE after it: " + reply.error().message);
  }
  const auto* report = std::get_if<protocol::PoseReport>(&*reply);
  if (!report) return Fail("the malformed SET_POSE was answered with " + Describe(*reply));
  if (!PosesMatch(report->odom_pose, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("the malformed SET_POSE changed the pose to " + Describe(report->odom_pose));
  }
  return Pass("SET_POSE with a 3-byte payload acknowledged, not executed");
}

Outcome Heartbeats(Suite& s) {
  Result<std::vector<RawFrame>> frames = s.probe.Listen(kHeartbeatListen);
  if (!frames) return Fail(frames.error().message);
  std::vector<std::uint32_t> uptimes;
  for (const RawFrame& f : *frames) {
    if (f.header.type != TypeId(MessageType::kHeartbeat)) continue;
    if (f.header.ack_requested()) return Fail("a HEARTBEAT sent reliably (ACK_REQUESTED)");
    if (!f.message) return Fail("a HEARTBEAT whose payload does not decode");
    uptimes.push_back(std::get<protocol::Heartbeat>(*f.message).uptime_ms);
  }
  if (uptimes.size() < 2) {
    return Fail(std::to_string(uptimes.size()) + " HEARTBEAT(s) in " + MillisText(kHeartbeatListen) +
                " of an idle link");
  }
  for (std::size_t i = 1; i < uptimes.size(); ++i) {
    if (uptimes[i] <= uptimes[i - 1]) return Fail("HEARTBEAT uptime went back");
  }
  return Pass(std::to_string(uptimes.size()) + " HEARTBEATs in " + MillisText(kHeartbeatListen) +
              ", uptime " + std::to_string(uptimes.front()) + " -> " +
              std::to_string(uptimes.back()) + " ms, best-effort");
}

namespace {

Outcome SequenceNumbers(Suite& s) {
  const SeqAudit& audit = s.probe.link().audit();
  if (audit.frames == 0) return Fail("no frame from the robot at all");
  if (audit.violations > 0) {
    return Fail(std::to_string(audit.violations) + " of " + std::to_string(audit.frames) +
                " frames broke the rule; first: " + audit.first_violation);
  }
  return Pass(std::to_string(audit.frames) +
              " frames from the robot: seq from 0, each new frame the next, mod 256");
}

constexpr CheckDef kFinalChecks[] = {
    {"sequence-numbers",
     "every new frame from the robot takes the next seq from 0; only retransmissions reuse one",
     false, SequenceNumbers},
};

}  // namespace

std::span<const CheckDef> FinalChecks() { return kFinalChecks; }

}  // namespace nxtmap::conformance::checks
