// The conformance checks a robot on a bench can pass (protocol/README.md sections 1 to 9,
// everything but motion).

#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include "common/angle.h"
#include "protocol/cobs.h"
#include "protocol/codec.h"
#include "protocol/crc16.h"
#include "robot-client/app/conformance_checks.h"

namespace nxtmap::robot::conformance {
namespace {

using namespace std::chrono_literals;
using protocol::FrameHeader;
using protocol::Message;
using protocol::MessageType;

// The pose the bench checks set and expect back (README section 10's SET_POSE vector).
const Pose2 kBenchPose = MakePose(0.25, 0.125, DegToRad(-45.0));
// Wire resolution: 1 mm, 0.1 degree (README section 8), with rounding.
constexpr double kPoseToleranceM = 0.0011;
constexpr double kPoseToleranceRad = DegToRad(0.11);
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

Outcome Handshake(Suite& s) {
  const protocol::Hello hello{protocol::kProtocolMajor, protocol::kProtocolMinor,
                              "nxtmap-conformance"};
  Result<Message> reply = s.probe.Ask(hello, MessageType::kHelloAck, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const auto& ack = std::get<protocol::HelloAck>(*reply);
  if (ack.major != protocol::kProtocolMajor) {
    return Fail("HELLO_ACK of major version " + std::to_string(ack.major));
  }
  if (ack.name.empty()) return Fail("HELLO_ACK without a robot name");
  const protocol::Capabilities& c = ack.capabilities;
  if (!(c.wheel_diameter_m > 0 && c.track_width_m > 0 && c.sonar_range_m > 0 &&
        c.sonar_half_angle_rad > 0 && c.sonar_half_angle_rad < kPi / 2 && c.max_sweep_count >= 1)) {
    return Fail("implausible capabilities (a zero wheel, track, sonar range or sweep count)");
  }
  s.hello_ack = ack;
  return Pass("HELLO_ACK " + std::to_string(ack.major) + "." + std::to_string(ack.minor) +
              " from '" + ack.name + "', " + (c.can_move ? "can move" : "cannot move") +
              ", max sweep " + std::to_string(c.max_sweep_count));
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
  return Pass("ACK of seq " + std::to_string(*seq) + " after " + Ms(latency) +
              "; every ACK so far well formed");
}

Outcome GetPose(Suite& s) {
  Result<Pose2> pose = AskPose(s);
  if (!pose) return Fail(pose.error().message);
  if (!std::isfinite(pose->x) || !std::isfinite(pose->y) || !(pose->theta > -kPi) ||
      !(pose->theta <= kPi)) {
    return Fail("POSE_REPORT " + Describe(*pose) + " is not a valid pose");
  }
  return Pass("POSE_REPORT " + Describe(*pose));
}

Outcome SetPose(Suite& s) {
  Result<Message> reply =
      s.probe.Ask(protocol::SetPose{kBenchPose}, MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const Pose2 reported = std::get<protocol::PoseReport>(*reply).odom_pose;
  if (!PosesMatch(reported, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("SET_POSE " + Describe(kBenchPose) + " answered with " + Describe(reported));
  }
  Result<Pose2> kept = AskPose(s);
  if (!kept) return Fail(kept.error().message);
  if (!PosesMatch(*kept, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("after SET_POSE " + Describe(kBenchPose) + ", GET_POSE gave " + Describe(*kept));
  }
  return Pass("POSE_REPORT " + Describe(reported) + ", kept by GET_POSE");
}

Outcome Reading(Suite& s) {
  Result<Message> reply =
      s.probe.Ask(protocol::ReadingRequest{}, MessageType::kReading, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const SonarReading& r = std::get<protocol::Reading>(*reply).reading;
  if (!PosesMatch(r.odom_pose, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("READING taken at " + Describe(r.odom_pose) + ", but the robot is at " +
                Describe(kBenchPose));
  }
  if (r.range_m && (*r.range_m < 0 || *r.range_m > 2.55)) {
    return Fail("READING range " + std::to_string(*r.range_m) + " m out of 0..2.54");
  }
  return Pass("READING bearing " + std::to_string(RadToDeg(r.bearing_rad)).substr(0, 5) + " deg, " +
              (r.range_m ? std::to_string(*r.range_m).substr(0, 5) + " m" : "no echo") + " at " +
              Describe(r.odom_pose));
}

Outcome Stop(Suite& s) {
  Result<Message> reply =
      s.probe.Ask(protocol::Stop{}, MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  return Pass("POSE_REPORT " + Describe(std::get<protocol::PoseReport>(*reply).odom_pose));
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
  if (!first) return Fail("no POSE_REPORT to GET_POSE within " + Ms(s.options.reply_timeout));
  if (!again) {
    return Fail("the unacknowledged POSE_REPORT (seq " + std::to_string(first->header.seq) +
                ") was not sent again within " + Ms(s.options.reply_timeout));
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
              " sent again with IS_RETRANSMIT after " + Ms(again->at - first->at) +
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

Outcome BadArgument(Suite& s) {
  const int max = s.hello_ack->capabilities.max_sweep_count;
  if (max >= 255) return Skip("the robot accepts every count a SWEEP_REQUEST can carry");
  const protocol::SweepRequest too_many{max + 1, DegToRad(15.0)};
  Result<Message> reply = s.probe.Ask(too_many, MessageType::kError, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const auto& e = std::get<protocol::ErrorMessage>(*reply);
  const bool can_move = s.hello_ack->capabilities.can_move;
  if (e.kind != protocol::ErrorKind::kBadArgument &&
      !(e.kind == protocol::ErrorKind::kNotSupported && !can_move)) {
    return Fail("SWEEP_REQUEST of " + std::to_string(max + 1) + " answered by " + Describe(*reply));
  }
  return Pass("SWEEP_REQUEST of " + std::to_string(max + 1) + " (max " + std::to_string(max) +
              "): " + Describe(*reply));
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
    return Fail(std::to_string(uptimes.size()) + " HEARTBEAT(s) in " + Ms(kHeartbeatListen) +
                " of an idle link");
  }
  for (std::size_t i = 1; i < uptimes.size(); ++i) {
    if (uptimes[i] <= uptimes[i - 1]) return Fail("HEARTBEAT uptime went back");
  }
  return Pass(std::to_string(uptimes.size()) + " HEARTBEATs in " + Ms(kHeartbeatListen) +
              ", uptime " + std::to_string(uptimes.front()) + " -> " +
              std::to_string(uptimes.back()) + " ms, best-effort");
}

Outcome MoveRefused(Suite& s) {
  const protocol::MoveTo move{MakePose(0.3, 0.125, 0.0)};
  Result<Message> reply = s.probe.Ask(move, MessageType::kError, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  if (std::get<protocol::ErrorMessage>(*reply).kind != protocol::ErrorKind::kNotSupported) {
    return Fail("MOVE_TO on a robot that cannot move answered by " + Describe(*reply));
  }
  return Pass("MOVE_TO refused: " + Describe(*reply));
}

constexpr CheckDef kBenchChecks[] = {
    {"version-refusal", "a HELLO of another major version is refused with ERROR version mismatch",
     false, VersionRefusal},
    {"handshake", "HELLO 1.0 is answered by HELLO_ACK 1.x with a name and capabilities", false,
     Handshake},
    {"ack", "a reliable command is acknowledged at once by an ACK (HAS_ACK, ack = its seq)", false,
     Acknowledgement},
    {"get-pose", "GET_POSE is answered by POSE_REPORT", false, GetPose},
    {"set-pose", "SET_POSE is answered by POSE_REPORT of the new pose, which GET_POSE keeps", false,
     SetPose},
    {"reading", "READING_REQUEST is answered by READING, stamped with the odometry pose", false,
     Reading},
    {"stop", "STOP is answered by POSE_REPORT", false, Stop},
    {"retransmission",
     "a reply left unacknowledged is sent again, same seq, IS_RETRANSMIT, until acknowledged",
     false, RobotRetransmits},
    {"duplicates", "a command sent twice with the same seq is acknowledged twice and executed once",
     false, Duplicates},
    {"bad-frames",
     "garbage, bad CRCs, truncated, overlong, reserved-flag and other-version frames are "
     "ignored without losing the next good frame",
     false, BadFrames},
    {"unknown-type", "a reliable frame of an unknown type is acknowledged, and the link goes on",
     false, UnknownType},
    {"bad-payload", "a command whose payload does not decode is acknowledged, not executed", false,
     BadPayload},
    {"bad-argument", "a SWEEP_REQUEST over the robot's max sweep count is refused with ERROR",
     false, BadArgument},
    {"move-refused", "a robot that cannot move refuses MOVE_TO with ERROR not supported", false,
     MoveRefused, /*bench_rig_only=*/true},
    {"heartbeat", "an idle robot sends best-effort HEARTBEATs about every second", false,
     Heartbeats},
};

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

std::span<const CheckDef> BenchChecks() { return kBenchChecks; }
std::span<const CheckDef> FinalChecks() { return kFinalChecks; }

}  // namespace nxtmap::robot::conformance
