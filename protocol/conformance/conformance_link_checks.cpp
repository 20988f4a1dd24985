// The conformance checks of the link itself (protocol/README.md sections 1 to 6):
// acknowledgements, the robot's retransmissions, duplicates, bad frames, unknown types,
// bad payloads, heartbeats, and the audits of the robot's sequence and command numbers.
// They run from the bench checks' table (conformance_bench_checks.cpp), the audits last.

#include "common/duration_text.h"
#include "protocol/conformance/conformance_link_checks.h"

#include <array>
#include <chrono>
#include <vector>

#include "protocol/cobs.h"
#include "protocol/codec.h"
#include "protocol/crc32c.h"
#include "protocol/conformance/conformance_bench_pose.h"
#include "protocol/conformance/conformance_checks.h"

namespace nxtmap::conformance::checks {
namespace {

using namespace std::chrono_literals;
using protocol::FrameHeader;
using protocol::Message;
using protocol::MessageType;

// README section 6: a HEARTBEAT when nothing was sent for 250 ms; a gap up to this long
// between two is forgiven to a loaded machine.
constexpr Duration kHeartbeatListen = std::chrono::milliseconds(1500);
constexpr Duration kHeartbeatGapLimit = std::chrono::milliseconds(450);

std::uint8_t TypeId(MessageType type) { return static_cast<std::uint8_t>(type); }

FrameHeader ReliableHeader(MessageType type, std::uint8_t seq) {
  return {protocol::kProtocolMajor, TypeId(type), seq, 0, protocol::kFlagAckRequested};
}

// A complete 2.0 frame whose CRC-32C is wrong (COBS and delimiters valid).
std::vector<std::uint8_t> FrameWithBadCrc(const FrameHeader& h,
                                          std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> raw = {h.version, h.type, h.seq, h.ack, h.flags};
  raw.insert(raw.end(), payload.begin(), payload.end());
  const std::uint32_t crc = protocol::Crc32c(raw) ^ 0x01010101u;
  for (int i = 0; i < 4; ++i) raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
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
  Result<SentCommand> sent = s.probe.Command(protocol::ReadingRequest{});
  if (!sent) return Fail(sent.error().message);
  // Any reply counts here, whatever its number: nothing but the READING may come.
  Result<Message> next = s.probe.NextReplyOf({0}, s.options.reply_timeout, "READING");
  if (!next) return Fail("to the READING_REQUEST that followed: " + next.error().message);
  if (protocol::TypeOf(*next) != MessageType::kReading) {
    return Fail(what_would_be_wrong + ": " + Describe(*next) + " came before the READING");
  }
  const protocol::CommandId number = protocol::CommandOf(*next);
  if (number != 0 && number != sent->number) {
    return Fail(what_would_be_wrong + ": " + Describe(*next) + " came for READING_REQUEST #" +
                std::to_string(sent->number));
  }
  return Pass("");
}

}  // namespace

Outcome Acknowledgement(Suite& s) {
  const TimePoint sent = s.probe.link().clock().Now();
  Result<SentCommand> command = s.probe.Command(protocol::GetPose{});
  if (!command) return Fail(command.error().message);
  const std::uint8_t seq = command->seq;
  const Duration latency = s.probe.link().clock().Now() - sent;
  Result<Message> reply = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail("to GET_POSE: " + reply.error().message);
  if (!s.probe.ack_format_violation().empty()) return Fail(s.probe.ack_format_violation());
  if (s.probe.AcksOf(seq) != 1) {
    return Fail("GET_POSE (seq " + std::to_string(seq) + ") acknowledged " +
                std::to_string(s.probe.AcksOf(seq)) + " times, sent once");
  }
  return Pass("ACK of seq " + std::to_string(seq) + " after " + MillisText(latency) +
              "; every ACK so far well formed");
}

Outcome RobotRetransmits(Suite& s) {
  RawLink& link = s.probe.link();
  link.set_auto_ack(false);
  const std::uint8_t our_seq = link.next_seq();
  if (Result<std::uint8_t> sent = link.Send(protocol::GetPose{s.probe.TakeNumber()}); !sent) {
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
  if (!first) {
    return Fail("no POSE_REPORT to GET_POSE within " + MillisText(s.options.reply_timeout));
  }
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
  const protocol::GetPose command{s.probe.TakeNumber()};
  const std::uint8_t seq = link.next_seq();
  s.probe.ResetAcks(seq);
  if (Result<std::uint8_t> sent = link.Send(command); !sent) return Fail(sent.error().message);
  if (Status again = link.Resend(command, seq); !again) return Fail(again.error().message);
  const TimePoint deadline = link.clock().Now() + s.options.reply_timeout;
  Result<Message> reply =
      s.probe.NextReplyOf({command.command}, s.options.reply_timeout, "POSE_REPORT");
  if (reply && protocol::TypeOf(*reply) != MessageType::kPoseReport) {
    return Fail("to GET_POSE: " + Describe(*reply));
  }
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
  Append(bytes,
         FrameWithBadCrc(bad_crc, protocol::Encode(protocol::GetPose{s.probe.TakeNumber()})));
  // A truncated SET_POSE (cut in the middle, then a delimiter).
  const FrameHeader cut = ReliableHeader(MessageType::kSetPose, link.TakeSeq());
  dropped_seqs.push_back(cut.seq);
  std::vector<std::uint8_t> whole = protocol::EncodeFrame(
      cut, protocol::Encode(protocol::SetPose{MakePose(1, 1, 1), s.probe.TakeNumber()}));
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
  Append(bytes, protocol::EncodeFrame(
                    reserved, protocol::Encode(protocol::GetPose{s.probe.TakeNumber()})));
  // Another major version on a version-dependent type (README section 7.2: dropped), in
  // version 1's framing (CRC-16) and in a later one's (CRC-32C).
  for (const std::uint8_t version : {std::uint8_t{1}, std::uint8_t{3}}) {
    FrameHeader other_version = ReliableHeader(MessageType::kSetPose, link.TakeSeq());
    other_version.version = version;
    dropped_seqs.push_back(other_version.seq);
    Append(bytes, protocol::EncodeFrame(other_version,
                                        protocol::Encode(protocol::SetPose{
                                            MakePose(2, 2, 2), s.probe.TakeNumber()})));
  }
  // Garbage with no delimiter after it, then the good frame at once: its leading 0x00 must
  // flush the garbage.
  Append(bytes, {0x05, 0x11, 0x22});
  const FrameHeader good = ReliableHeader(MessageType::kGetPose, link.TakeSeq());
  const protocol::CommandId good_number = s.probe.TakeNumber();
  Append(bytes, protocol::EncodeFrame(good, protocol::Encode(protocol::GetPose{good_number})));
  for (std::uint8_t seq : dropped_seqs) s.probe.ResetAcks(seq);
  s.probe.ResetAcks(good.seq);
  if (Status sent = link.SendBytes(bytes); !sent) return Fail(sent.error().message);

  if (Status acked = s.probe.AwaitAck(good.seq, s.options.reply_timeout); !acked) {
    return Fail("the good GET_POSE after the bad frames: " + acked.error().message);
  }
  Result<Message> reply =
      s.probe.NextReplyOf({good_number}, s.options.reply_timeout, "POSE_REPORT");
  if (!reply) return Fail("the good GET_POSE after the bad frames: " + reply.error().message);
  if (protocol::TypeOf(*reply) != MessageType::kPoseReport) {
    return Fail("the good GET_POSE after the bad frames was answered by " + Describe(*reply));
  }
  const Pose2 pose = std::get<protocol::PoseReport>(*reply).odom_pose;
  if (!PosesMatch(pose, kBenchPose, kKeptPoseToleranceM, kKeptPoseToleranceRad)) {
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
      "garbage, bad CRC-32C, truncated, overlong, reserved flag, versions 1 and 3: none "
      "acknowledged or executed; the GET_POSE right after them answered");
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
  Result<SentCommand> sent = s.probe.Command(protocol::GetPose{});
  if (!sent) return Fail(sent.error().message);
  Result<Message> reply = s.probe.NextReplyOf({sent->number, 0}, s.options.reply_timeout,
                                              "POSE_REPORT");
  if (!reply) return Fail("to the GET_POSE after it: " + reply.error().message);
  std::string answered = "ignored";
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*reply)) {
    if (e->kind != protocol::ErrorKind::kUnknownCommand) {
      return Fail("type 0x7e answered by " + Describe(*reply));
    }
    answered = "answered by ERROR unknown command";
    if (e->command != 0) return Fail("ERROR unknown command with number " +
                                     std::to_string(e->command) + ", not 0");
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
  // The command number and 1 of the pose's 10 bytes (README section 8: a field missing).
  const protocol::CommandId number = s.probe.TakeNumber();
  const std::array<std::uint8_t, 3> short_pose = {static_cast<std::uint8_t>(number & 0xFF),
                                                  static_cast<std::uint8_t>(number >> 8), 0x10};
  if (Status sent = link.SendFrame(h, short_pose); !sent) return Fail(sent.error().message);
  if (Status acked = s.probe.AwaitAck(h.seq, s.options.reply_timeout); !acked) {
    return Fail("a SET_POSE with a 3-byte payload: " + acked.error().message);
  }
  Result<SentCommand> sent = s.probe.Command(protocol::GetPose{});
  if (!sent) return Fail(sent.error().message);
  // README section 9.2: no reply at all to a command that does not decode.
  Result<Message> reply =
      s.probe.NextReplyOf({sent->number, number}, s.options.reply_timeout, "POSE_REPORT");
  if (!reply) return Fail("to the GET_POSE after it: " + reply.error().message);
  if (protocol::TypeOf(*reply) != MessageType::kPoseReport ||
      protocol::CommandOf(*reply) == number) {
    return Fail("the malformed SET_POSE was answered with " + Describe(*reply));
  }
  const auto* report = std::get_if<protocol::PoseReport>(&*reply);
  if (!report) return Fail("the malformed SET_POSE was answered with " + Describe(*reply));
  if (!PosesMatch(report->odom_pose, kBenchPose, kKeptPoseToleranceM, kKeptPoseToleranceRad)) {
    return Fail("the malformed SET_POSE changed the pose to " + Describe(report->odom_pose));
  }
  return Pass("SET_POSE with a 3-byte payload acknowledged, not executed, not answered");
}

Outcome Heartbeats(Suite& s) {
  Result<std::vector<RawFrame>> frames = s.probe.Listen(kHeartbeatListen);
  if (!frames) return Fail(frames.error().message);
  std::vector<std::uint32_t> uptimes;
  std::vector<TimePoint> times;
  for (const RawFrame& f : *frames) {
    if (f.header.type != TypeId(MessageType::kHeartbeat)) continue;
    if (f.header.ack_requested()) return Fail("a HEARTBEAT sent reliably (ACK_REQUESTED)");
    if (!f.message) return Fail("a HEARTBEAT whose payload does not decode");
    uptimes.push_back(std::get<protocol::Heartbeat>(*f.message).uptime_ms);
    times.push_back(f.at);
  }
  const std::size_t expected = static_cast<std::size_t>(kHeartbeatListen / kHeartbeatGapLimit);
  if (uptimes.size() < expected) {
    return Fail(std::to_string(uptimes.size()) + " HEARTBEAT(s) in " +
                MillisText(kHeartbeatListen) + " of an idle link (one every 250 ms expected)");
  }
  Duration longest = Duration::zero();
  for (std::size_t i = 1; i < uptimes.size(); ++i) {
    if (uptimes[i] <= uptimes[i - 1]) return Fail("HEARTBEAT uptime went back");
    longest = std::max(longest, times[i] - times[i - 1]);
  }
  if (longest > kHeartbeatGapLimit) {
    return Fail("two HEARTBEATs " + MillisText(longest) + " apart on an idle link (250 ms)");
  }
  return Pass(std::to_string(uptimes.size()) + " HEARTBEATs in " + MillisText(kHeartbeatListen) +
              " at most " + MillisText(longest) + " apart, uptime " +
              std::to_string(uptimes.front()) + " -> " + std::to_string(uptimes.back()) +
              " ms, best-effort");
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

Outcome CommandNumbers(Suite& s) {
  const NumberAudit& audit = s.probe.number_audit();
  if (audit.replies == 0) return Fail("no reply to a numbered command at all");
  if (audit.unnumbered > 0) {
    return Fail(std::to_string(audit.unnumbered) + " of " + std::to_string(audit.replies) +
                " replies carried no command number; first: " + audit.first_violation);
  }
  return Pass(std::to_string(audit.replies) + " replies matched by their command's number" +
              (audit.ignored > 0 ? ", " + std::to_string(audit.ignored) +
                                       " of earlier commands passed over"
                                 : std::string()));
}

constexpr CheckDef kFinalChecks[] = {
    {"sequence-numbers",
     "every new frame from the robot takes the next seq from 0; only retransmissions reuse one",
     false, SequenceNumbers},
    {"command-numbers", "every reply and ERROR carries the number of the command it answers",
     false, CommandNumbers},
};

}  // namespace

std::span<const CheckDef> FinalChecks() { return kFinalChecks; }

}  // namespace nxtmap::conformance::checks
