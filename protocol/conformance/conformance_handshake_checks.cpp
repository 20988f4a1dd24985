// The conformance checks before and of the handshake (protocol/README.md section 7): a
// command before HELLO is ignored; a HELLO of another major is refused with ERROR version
// mismatch in the framing of the HELLO's version, and the connection stays open; then the
// HELLO of 2.0 on the same connection is answered by HELLO_ACK, which echoes the session,
// says it is new, and carries the schema hash and the token's proof. They run first, well
// inside the robot's 5 s handshake deadline.

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "common/duration_text.h"
#include "protocol/codec.h"
#include "protocol/conformance/conformance_checks.h"
#include "protocol/hello_proof.h"
#include "protocol/schema.h"

namespace nxtmap::conformance::checks {
namespace {

using namespace std::chrono_literals;
using protocol::FrameHeader;
using protocol::Message;
using protocol::MessageType;

// How long a command before HELLO is watched for a reply that must not come.
constexpr Duration kBeforeHelloListen = 500ms;

std::uint8_t TypeId(MessageType type) { return static_cast<std::uint8_t>(type); }

std::string Hex(std::uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", v);
  return text;
}

Outcome BeforeHello(Suite& s) {
  Result<SentCommand> sent = s.probe.Command(protocol::GetPose{});
  if (!sent) return Fail("a GET_POSE before HELLO: " + sent.error().message);
  Result<std::vector<RawFrame>> frames = s.probe.Listen(kBeforeHelloListen);
  if (!frames) return Fail(frames.error().message);
  for (const RawFrame& f : *frames) {
    if (!f.message || f.header.type == TypeId(MessageType::kAck) ||
        f.header.type == TypeId(MessageType::kHeartbeat) ||
        protocol::IsStatusReport(protocol::TypeOf(*f.message))) {
      continue;
    }
    return Fail("GET_POSE #" + std::to_string(sent->number) + " before HELLO answered by " +
                Describe(*f.message));
  }
  return Pass("GET_POSE #" + std::to_string(sent->number) +
              " before HELLO acknowledged, no reply in " + MillisText(kBeforeHelloListen));
}

// Sends a HELLO of major `major` in a frame of version byte `version` (its payload in
// version 1's layout for version 1) and checks the refusal: its ACK and an ERROR version
// mismatch, both frames of that version byte, the ERROR in version 1's layout for 1.
Outcome Refusal(Suite& s, std::uint8_t version, std::uint8_t major, std::uint8_t minor) {
  RawLink& link = s.probe.link();
  const std::string what = "HELLO " + std::to_string(major) + "." + std::to_string(minor) +
                           " in a version-" + std::to_string(version) + " frame";
  protocol::Hello hello = MakeHello(s);
  hello.major = major;
  hello.minor = minor;
  const std::vector<std::uint8_t> payload =
      version == 1 ? protocol::EncodeV1(hello) : protocol::Encode(hello);
  const FrameHeader h{version, TypeId(MessageType::kHello), link.TakeSeq(), 0,
                      protocol::kFlagAckRequested};
  if (Status sent = link.SendFrame(h, payload); !sent) return Fail(sent.error().message);
  std::optional<RawFrame> ack, error;
  const TimePoint deadline = link.clock().Now() + s.options.reply_timeout;
  while (!error && link.clock().Now() < deadline) {
    Result<std::optional<RawFrame>> frame = link.Read(deadline - link.clock().Now());
    if (!frame) return Fail(frame.error().message);
    if (!frame->has_value()) break;
    const RawFrame& f = **frame;
    if (f.header.type == TypeId(MessageType::kAck) && f.header.ack == h.seq && !ack) ack = f;
    if (f.header.type == TypeId(MessageType::kError) && !f.repeat) error = f;
    if (f.header.type == TypeId(MessageType::kHelloAck)) {
      return Fail(what + " was accepted: HELLO_ACK");
    }
  }
  if (!ack) return Fail(what + " was not acknowledged");
  if (ack->header.version != version) {
    return Fail(what + " acknowledged in a version-" + std::to_string(ack->header.version) +
                " frame, not " + std::to_string(version));
  }
  if (!error) return Fail(what + ": no ERROR within " + MillisText(s.options.reply_timeout));
  if (!error->message) return Fail(what + ": an ERROR whose payload does not decode");
  const auto& e = std::get<protocol::ErrorMessage>(*error->message);
  if (e.kind != protocol::ErrorKind::kVersionMismatch) {
    return Fail(what + " answered by " + Describe(*error->message) + ", not version mismatch");
  }
  if (error->header.version != version) {
    return Fail(what + " refused in a version-" + std::to_string(error->header.version) +
                " frame: a peer of version " + std::to_string(version) + " cannot read it");
  }
  if (version == 1 && error->payload != protocol::EncodeV1(*error->message)) {
    return Fail(what + " refused with " + std::to_string(error->payload.size()) +
                " payload bytes, not version 1's " +
                std::to_string(protocol::EncodeV1(*error->message).size()) +
                " (a 1.x peer requires exact lengths)");
  }
  return Pass(what + ": ACK and ERROR version mismatch \"" + e.text + "\" in version-" +
              std::to_string(version) + " frames");
}

Outcome VersionRefusal(Suite& s) { return Refusal(s, 1, 1, 1); }
Outcome LaterVersionRefusal(Suite& s) { return Refusal(s, 3, 3, 0); }

Outcome Handshake(Suite& s) {
  const protocol::Hello hello = MakeHello(s);
  Result<Message> reply = s.probe.Ask(hello, MessageType::kHelloAck, s.options.reply_timeout);
  if (!reply) {
    const std::string text = reply.error().message;
    if (text.find("not authorised") != std::string::npos) {
      return Fail(text + " (the robot has a token: give --token-file)");
    }
    return Fail(text + " (after the version refusals: the connection must stay open)");
  }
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
              " from '" + ack.name + "' on the connection of the refusals, " +
              (c.can_move ? "can move" : "cannot move") + ", max sweep " +
              std::to_string(c.max_sweep_count));
}

Outcome HelloAckSession(Suite& s) {
  if (!s.hello_ack) return Fail("not run: no handshake");
  const protocol::HelloAck& ack = *s.hello_ack;
  if (ack.session_id != s.hello.session_id) {
    return Fail("HELLO_ACK session id " + Hex(ack.session_id) + ", the HELLO's was " +
                Hex(s.hello.session_id));
  }
  if (ack.resumed) return Fail("HELLO_ACK says resumed for a session the robot never saw");
  const std::uint64_t proof =
      s.key ? protocol::AckProof(*s.key, s.hello.nonce, s.hello.session_id) : 0;
  if (ack.proof != proof) {
    return Fail(s.key ? "HELLO_ACK proof is not AckProof of the token"
                      : "HELLO_ACK proof is not 0 without a token");
  }
  std::string hash = "schema hash " + Hex(ack.schema_hash);
  if (ack.minor == protocol::kProtocolMinor) {
    if (ack.schema_hash != protocol::kSchemaHash) {
      return Fail("HELLO_ACK 2." + std::to_string(ack.minor) + " with " + hash + ", this "
                  "suite's is " + Hex(protocol::kSchemaHash) + ": another message set");
    }
    hash += " as this suite's";
  } else {
    hash += " (minor " + std::to_string(ack.minor) + ": not compared)";
  }
  return Pass("session " + Hex(ack.session_id) + " echoed, not resumed, " +
              (s.key ? "the token's proof" : "proof 0 without a token") + ", " + hash);
}

constexpr CheckDef kHandshakeChecks[] = {
    {"before-hello", "a command before HELLO is acknowledged and ignored: no reply", false,
     BeforeHello},
    {"version-refusal",
     "a HELLO 1.1 in version 1's framing is refused with ERROR version mismatch in version 1's "
     "framing (ver 1, CRC-16, version 1's payload)",
     false, VersionRefusal},
    {"version-refusal-later",
     "a HELLO 3.0 is refused with ERROR version mismatch in a frame of its version byte", false,
     LaterVersionRefusal},
    {"handshake",
     "after the refusals the connection is open, and HELLO 2.0 is answered by HELLO_ACK 2.x "
     "with a name and capabilities",
     false, Handshake},
    {"hello-ack-session",
     "HELLO_ACK echoes the session id, is not resumed for a new session, and carries the "
     "schema hash and the token's proof",
     false, HelloAckSession},
};

}  // namespace

std::span<const CheckDef> HandshakeChecks() { return kHandshakeChecks; }

}  // namespace nxtmap::conformance::checks
